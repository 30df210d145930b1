wvbi_add_test(test_meshio_foundation LABELS unit
  SOURCES test_diagnostics.cpp test_progress.cpp test_path_probe.cpp
  LIBS meshio)
wvbi_add_test(test_meshio_inp LABELS unit
  SOURCES test_inp_reader.cpp test_inp_properties.cpp test_inp_malformed.cpp test_mode_sets.cpp
  LIBS meshio)
wvbi_add_test(test_meshio_import_cli LABELS integration
  SOURCES test_import_cli.cpp
  LIBS meshio)
add_dependencies(test_meshio_import_cli wvbi)  # it runs the executable
# The .frd reader on real CalculiX 2.20 files (tests/data/frd); needs no ccx to run.
wvbi_add_test(test_meshio_frd_ccx LABELS unit SOURCES test_frd_ccx.cpp LIBS meshio)
# SVG plots through the real gnuplot (an external process, hence integration).
wvbi_add_test(test_meshio_gnuplot LABELS integration SOURCES test_gnuplot.cpp LIBS meshio)
# The shared infrastructure of the I/O base: HDF5 helpers and the typed YAML config reader.
wvbi_add_test(test_meshio_h5io LABELS unit SOURCES test_h5io.cpp LIBS meshio)
wvbi_add_test(test_meshio_config LABELS unit SOURCES test_config_reader.cpp LIBS meshio)
# Hostile YAML and input-file limits (issue 10): alias bombs, depth, lengths, duplicates, NUL,
# tabs, FIFOs and devices, size caps, whole numbers beyond 2^53.
wvbi_add_test(test_meshio_yaml_limits LABELS unit SOURCES test_yaml_limits.cpp LIBS meshio)
# The VTK XML writer (issue 16); the read-back with VTK itself is test_export_cli.
wvbi_add_test(test_meshio_vtu LABELS unit SOURCES test_vtu.cpp LIBS meshio)
