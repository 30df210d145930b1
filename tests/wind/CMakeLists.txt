# Skew wind fields (issue 4).
wvbi_add_test(test_wind_geometry LABELS unit SOURCES test_wind_geometry.cpp LIBS wvbi_wind)
wvbi_add_test(test_wind_generator LABELS unit SOURCES test_wind_generator.cpp LIBS wvbi_wind)
wvbi_add_test(test_wind_statistics LABELS unit SOURCES test_wind_statistics.cpp LIBS wvbi_wind TIMEOUT 120)
wvbi_add_test(test_wind_cli LABELS integration SOURCES test_wind_cli.cpp LIBS wvbi_wind)
add_dependencies(test_wind_cli wvbi)
wvbi_add_test(test_wind_welch LABELS unit SOURCES test_wind_welch.cpp LIBS wvbi_wind)
# TurbSim .bts files and their mapping to the wind field (issue 16).
wvbi_add_test(test_wind_turbsim_bts LABELS unit SOURCES test_turbsim_bts.cpp LIBS wvbi_wind)
# Files written by TurbSim itself against TurbSim's own summary (issue 16).
wvbi_add_test(test_wind_turbsim_files LABELS unit SOURCES test_turbsim_files.cpp LIBS wvbi_wind)
