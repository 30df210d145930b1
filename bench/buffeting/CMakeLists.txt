wvbi_add_bench(bench_buffeting SOURCES bench_buffeting.cpp LIBS wvbi_buffeting)
target_compile_definitions(bench_buffeting PRIVATE WVBI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
