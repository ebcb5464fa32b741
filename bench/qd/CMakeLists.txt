safeite_add_bench(NAME bench_qd SOURCES bench_qd.cpp LIBS safeite::qd)
