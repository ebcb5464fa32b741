safeite_add_test(NAME test_core SOURCES test_rng.cpp test_config.cpp test_io.cpp test_stats.cpp LIBS safeite::core LABELS unit)
