wvbi_add_bench(bench_modal SOURCES bench_modal.cpp deck_generator.cpp viaduct_generator.cpp LIBS modal fmt::fmt)
