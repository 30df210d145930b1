# wvbi_report: the study's HTML report page (paper Figs. 8, 12, 14, 15, 16, findings, parameters,
# provenance; docs/report.md). It reads every input with its producer's reader: the aggregate
# (study), a crossing (vbi), a wind field and its Welch statistics (wind), buffeting runs, the
# modal basis; and draws with meshio's gnuplot.
wvbi_add_area(report LINKS meshio modal wvbi_wind wvbi_buffeting wvbi_vbi wvbi_study fmt::fmt yaml-cpp)
