# wvbi_study: statistics of a study over records and angles (the aggregate of the vbi runs),
# regression of key figures against a baseline, and its HTML report page. The aggregate and the
# key figures read every output through its producer's one reader: vbi (run.h5), wind, road,
# modal, buffeting.
wvbi_add_area(study LINKS meshio modal wvbi_wind wvbi_road wvbi_buffeting wvbi_vbi fmt::fmt yaml-cpp)
