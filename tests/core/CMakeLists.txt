safeite_add_test(NAME test_core SOURCES test_rng.cpp test_config.cpp test_io.cpp test_stats.cpp test_range.cpp test_format.cpp LIBS safeite::core LABELS unit)
# The thread task farm: also run under TSan (label threads).
safeite_add_test(NAME test_task_farm SOURCES test_task_farm.cpp LIBS safeite::core Threads::Threads LABELS threads)
