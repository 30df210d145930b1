# wvbi_vbi: the coupled wind-vehicle-bridge solver of paper Eq. (17) and the accident-risk ratios
# of Eq. (28) (docs/vbi.md). The stage's assembly (vbi_run.cpp) reads the other areas' files and
# uses their force models: buffeting (deck wind in modal form), vehicle (vehicle.h5, wind on
# vehicles), road (road.h5), aero (deck coefficients), wind (the wind file).
wvbi_add_area(vbi LINKS meshio modal wvbi_wind wvbi_aero wvbi_buffeting wvbi_road wvbi_vehicle
              Eigen3::Eigen fmt::fmt yaml-cpp)
