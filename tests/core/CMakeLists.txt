safeite_add_test(NAME test_core SOURCES test_rng.cpp test_config.cpp test_io.cpp test_stats.cpp test_range.cpp test_field.cpp test_format.cpp test_experiment_layout.cpp LIBS safeite::core LABELS unit)
# Child processes and the MPI-launch test.
safeite_add_test(NAME test_process SOURCES test_child_process.cpp test_mpi_launch.cpp LIBS safeite::core LABELS unit)
# The thread pool and the task farm on it: also run under TSan (label threads).
safeite_add_test(NAME test_task_farm SOURCES test_task_farm.cpp test_thread_pool.cpp LIBS safeite::core Threads::Threads LABELS threads)
