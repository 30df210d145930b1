# wvbi_road: road roughness profiles of the wheel lines (paper Sect. 4, Eq. 15-16; Sect. 5.4,
# Eq. 27), their HDF5 file (reader and writer) and the in-memory profile the coupled solver reads.
# The counter-based random phases and the FFTW planner lock it shares with the wind generator
# are meshio's (meshio/random_phases.hpp, meshio/library_locks.hpp).
wvbi_add_area(road LINKS meshio PkgConfig::FFTW3 yaml-cpp Threads::Threads)
