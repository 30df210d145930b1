wvbi_add_test(test_cli LABELS integration SOURCES test_cli.cpp LIBS workflows)
add_dependencies(test_cli wvbi)

# Pipeline engine (issue 5). The test-only `echo` stage lives here, never in builtin_stages.cpp.
add_library(wvbi_test_stages STATIC test_stages.cpp)
target_link_libraries(wvbi_test_stages PUBLIC workflows)
wvbi_target_defaults(wvbi_test_stages)
wvbi_add_test(test_pipeline LABELS unit
  SOURCES test_pipeline_load.cpp test_pipeline_run.cpp test_pipeline_dag.cpp test_stage_registry.cpp
    test_plan_cache.cpp
  LIBS wvbi_test_stages)
# The wvbi command line plus the echo stage, for tests that need real processes.
add_executable(wvbi_test_driver pipeline_driver.cpp)
target_link_libraries(wvbi_test_driver PRIVATE wvbi_test_stages wvbi_cli)
wvbi_target_defaults(wvbi_test_driver)
foreach(t resume store mpi slurm)
  wvbi_add_test(test_pipeline_${t} LABELS integration TIMEOUT 120
    SOURCES test_pipeline_${t}.cpp LIBS wvbi_test_stages)
  target_compile_definitions(test_pipeline_${t} PRIVATE
    WVBI_TEST_DRIVER="$<TARGET_FILE:wvbi_test_driver>")
  add_dependencies(test_pipeline_${t} wvbi_test_driver)
endforeach()
# The Slurm test starts daemons shared by the machine: never two at once.
set_tests_properties(test_pipeline_slurm PROPERTIES RESOURCE_LOCK slurm)
wvbi_add_test(test_pipeline_example LABELS integration TIMEOUT 120
  SOURCES test_pipeline_example.cpp LIBS wvbi_test_stages)
target_compile_definitions(test_pipeline_example PRIVATE WVBI_TEST_DRIVER="")
add_dependencies(test_pipeline_example wvbi)
# The h5py examples of docs/formats.md (examples/python/) on real outputs.
wvbi_add_test(test_python_examples LABELS integration SOURCES test_python_examples.cpp LIBS workflows)
add_dependencies(test_python_examples wvbi)
# Every documented key of every stage kind changes the task key (issue 9): the docs' key tables
# against tests/data/stage_params/<kind>/*.yaml.
wvbi_add_test(test_task_keys LABELS unit SOURCES test_task_keys.cpp LIBS workflows)
# Output paths and write faults of the stand-alone commands (issue 10).
wvbi_add_test(test_output_paths LABELS integration SOURCES test_output_paths.cpp LIBS workflows)
add_dependencies(test_output_paths wvbi)
# `wvbi export` on real outputs of every stage; VTU read back with VTK (python3-vtk9) (issue 16).
wvbi_add_test(test_export_cli LABELS integration SOURCES test_export_cli.cpp LIBS workflows)
add_dependencies(test_export_cli wvbi)
