wvbi_add_test(test_modal_eigensolver LABELS unit SOURCES test_eigensolver.cpp LIBS modal)
# Beam finite elements, sections, constraints, participation (helper "fe").
wvbi_add_test(test_modal_beam_modes LABELS unit SOURCES test_beam_modes.cpp LIBS modal)
wvbi_add_test(test_modal_fe_sections LABELS unit SOURCES test_fe_sections.cpp LIBS modal)
wvbi_add_test(test_modal_fe_constraints LABELS unit SOURCES test_fe_constraints.cpp LIBS modal)
wvbi_add_test(test_modal_fe_participation LABELS unit SOURCES test_fe_participation.cpp LIBS modal)
wvbi_add_test(test_modal_basis LABELS unit SOURCES test_modal_basis.cpp LIBS modal)
wvbi_add_test(test_modal_cli LABELS integration SOURCES test_modal_cli.cpp LIBS modal)
add_dependencies(test_modal_cli wvbi)
wvbi_add_test(test_modal_fe_inp LABELS unit SOURCES test_fe_inp.cpp LIBS modal)
wvbi_add_test(test_modal_eigensolver_spectra LABELS unit SOURCES test_eigensolver_spectra.cpp LIBS modal)
wvbi_add_test(test_modal_eigensolver_singular LABELS unit SOURCES test_eigensolver_singular.cpp LIBS modal)
# wvbi modal against CalculiX 2.20 on the decks of tests/data/frd (skips when ccx is absent).
wvbi_add_test(test_modal_ccx_crosscheck LABELS integration SOURCES test_ccx_crosscheck.cpp
  LIBS modal
  TIMEOUT 60)
add_dependencies(test_modal_ccx_crosscheck wvbi)
# The reference long bridge (examples/long-bridge): generator output and modes vs the paper.
wvbi_add_test(test_modal_reference_bridge LABELS integration SOURCES test_reference_bridge.cpp
  LIBS modal TIMEOUT 120)
add_dependencies(test_modal_reference_bridge wvbi)
# Repeated, clustered and degenerate spectra, and the generated deck family (issue 11).
wvbi_add_test(test_modal_eigensolver_family LABELS unit SOURCES test_eigensolver_family.cpp
  "${PROJECT_SOURCE_DIR}/bench/modal/viaduct_generator.cpp" LIBS modal fmt::fmt)
target_include_directories(test_modal_eigensolver_family PRIVATE "${PROJECT_SOURCE_DIR}/bench/modal")
wvbi_add_test(test_modal_zero_modes LABELS unit SOURCES test_zero_modes.cpp
  "${PROJECT_SOURCE_DIR}/bench/modal/viaduct_generator.cpp" LIBS modal fmt::fmt)
target_include_directories(test_modal_zero_modes PRIVATE "${PROJECT_SOURCE_DIR}/bench/modal")
# A tight cluster resolved whole by subspace iteration (issue 11).
wvbi_add_test(test_modal_eigensolver_cluster LABELS unit SOURCES test_eigensolver_cluster.cpp LIBS modal)
target_include_directories(test_modal_eigensolver_cluster PRIVATE "${PROJECT_SOURCE_DIR}/modal/src")
# The own LDLᵀ factorisation of K − σM against CHOLMOD's on the deck family (issue 11).
wvbi_add_test(test_modal_ldlt_factor LABELS unit SOURCES test_ldlt_factor.cpp
  "${PROJECT_SOURCE_DIR}/bench/modal/viaduct_generator.cpp" "${PROJECT_SOURCE_DIR}/bench/modal/deck_generator.cpp"
  LIBS modal fmt::fmt)
target_include_directories(test_modal_ldlt_factor PRIVATE "${PROJECT_SOURCE_DIR}/bench/modal"
  "${PROJECT_SOURCE_DIR}/modal/src")
# The modal basis as VTK cells and as mode-shape CSV (issue 16).
wvbi_add_test(test_modal_export LABELS unit SOURCES test_modal_export.cpp LIBS modal)
