wvbi_add_bench(bench_road SOURCES bench_road.cpp LIBS wvbi_road)
