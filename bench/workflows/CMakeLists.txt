wvbi_add_bench(bench_pipeline SOURCES bench_pipeline.cpp LIBS workflows)
# The no-op run through the real executable (process start included): the issue-10 CLI figure.
wvbi_add_bench(bench_noop_cli SOURCES bench_noop_cli.cpp)
target_compile_definitions(bench_noop_cli PRIVATE WVBI_EXE="$<TARGET_FILE:wvbi>"
                                                  WVBI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_noop_cli PRIVATE fmt::fmt)
target_include_directories(bench_noop_cli PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
add_dependencies(bench_noop_cli wvbi)
