safeite_add_bench(NAME bench_adapter SOURCES bench_adapter.cpp LIBS safeite::ite)
