# The study report (issue 15): its parameters, figures, and the page in a real browser.
wvbi_add_test(test_report_config LABELS unit SOURCES test_report_config.cpp LIBS wvbi_report)
wvbi_add_test(test_report_figures LABELS unit SOURCES test_report_figures.cpp LIBS wvbi_report)
wvbi_add_test(test_report_risk LABELS unit SOURCES test_report_risk.cpp LIBS wvbi_report)
wvbi_add_test(test_report_browser LABELS integration SOURCES test_report_browser.cpp LIBS wvbi_report TIMEOUT 900)
add_dependencies(test_report_browser wvbi)
