# Deck wind loads, modal integration and the buffeting stage (issue 12).
wvbi_add_test(test_buffeting_loads LABELS unit SOURCES test_deck_wind_loads.cpp LIBS wvbi_buffeting)
wvbi_add_test(test_buffeting_integration LABELS unit SOURCES test_modal_integration.cpp LIBS wvbi_buffeting)
wvbi_add_test(test_buffeting_spectra LABELS unit SOURCES test_buffeting_spectra.cpp LIBS wvbi_buffeting TIMEOUT 120)
wvbi_add_test(test_buffeting_cli LABELS integration SOURCES test_buffeting_cli.cpp LIBS wvbi_buffeting)
add_dependencies(test_buffeting_cli wvbi)
wvbi_add_test(test_buffeting_io LABELS unit SOURCES test_buffeting_io.cpp LIBS wvbi_buffeting)
wvbi_add_test(test_row_extremes LABELS unit SOURCES test_row_extremes.cpp LIBS wvbi_buffeting)
wvbi_add_test(test_buffeting_threads LABELS unit SOURCES test_buffeting_threads.cpp LIBS wvbi_buffeting)
