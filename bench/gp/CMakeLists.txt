safeite_add_bench(NAME bench_gp SOURCES bench_adaptation_iteration.cpp LIBS safeite::bo safeite::gp)
