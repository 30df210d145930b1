# Road roughness (issue 13).
wvbi_add_test(test_road_spectrum LABELS unit SOURCES test_road_spectrum.cpp LIBS wvbi_road)
wvbi_add_test(test_road_generator LABELS unit SOURCES test_road_generator.cpp LIBS wvbi_road)
wvbi_add_test(test_road_io LABELS unit SOURCES test_road_io.cpp LIBS wvbi_road)
wvbi_add_test(test_road_cli LABELS integration SOURCES test_road_cli.cpp LIBS wvbi_road)
add_dependencies(test_road_cli wvbi)
wvbi_add_test(test_road_statistics LABELS unit SOURCES test_road_statistics.cpp LIBS wvbi_road TIMEOUT 120)
