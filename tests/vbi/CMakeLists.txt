# Coupled wind-vehicle-bridge solver and accident risk (issue 14, docs/vbi.md).
wvbi_add_test(test_vbi_deck_line LABELS unit SOURCES test_vbi_deck_line.cpp LIBS wvbi_vbi)
wvbi_add_test(test_vbi_benchmarks LABELS unit SOURCES test_vbi_benchmarks.cpp LIBS wvbi_vbi)
wvbi_add_test(test_vbi_risk LABELS unit SOURCES test_vbi_risk.cpp LIBS wvbi_vbi)
wvbi_add_test(test_vbi_schemes LABELS unit SOURCES test_vbi_schemes.cpp LIBS wvbi_vbi)
wvbi_add_test(test_vbi_stage LABELS unit SOURCES test_vbi_stage.cpp LIBS wvbi_vbi)
