# The project's own checks (label unit): no function over 80 lines in src/, apps/ and python/src/
# (scripts/check_function_length, docs/architecture.md), and that check on its fixture, which has a
# long function, so that it is seen to fail.
add_test(NAME function_length
  COMMAND ${SAFEITE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_function_length --max 80
          ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/apps ${PROJECT_SOURCE_DIR}/python/src)
add_test(NAME check_function_length_fixture
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_function_length.py
          ${PROJECT_SOURCE_DIR}/scripts/check_function_length)
set_tests_properties(function_length check_function_length_fixture PROPERTIES LABELS unit TIMEOUT 60)
# The committed dependency diagram (docs/dependencies.dot and .svg, the table in docs/architecture.md)
# against the build's (cmake/SafeIteDependencyGraph.cmake). Only the full configuration is the
# committed one; any other build reports the test as skipped, with the reason.
if(TARGET safe-ite AND TARGET safeite_python AND TARGET safeite_qd_mpi)
  add_test(NAME dependency_graph
    COMMAND ${CMAKE_COMMAND} -DMODE=check -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/cmake/dependency_graph.cmake)
else()
  add_test(NAME dependency_graph
    COMMAND sh -c "echo 'dependency_graph: skipped: the committed diagram is of the full build (sim, MPI, Python module)'; exit 77")
endif()
set_tests_properties(dependency_graph PROPERTIES LABELS unit TIMEOUT 60 SKIP_RETURN_CODE 77)

# Map-level statistics (scripts/map_stats.py, report.py): the sign-flip test and the hierarchical
# bootstrap against brute-force enumerations, Holm, the per-map medians of a tiny runs.csv.
add_test(NAME map_stats
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_map_stats.py ${PROJECT_SOURCE_DIR}/scripts)
# Runs of experiments that differ only in their maps merged for one report (scripts/merge_runs.py).
add_test(NAME merge_runs
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_merge_runs.py ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(merge_runs PROPERTIES LABELS unit TIMEOUT 60)
# The committed-data pipeline (scripts/export_results.py, scripts/results_pages.py) on synthetic
# experiment folders, with a stand-in safe-ite.
add_test(NAME results_pages_generator
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_results_pages.py ${PROJECT_SOURCE_DIR}/scripts)
# The committed results pages (docs/results*.md) against what results_pages.py makes of the committed
# data (results/<preset>/): stale when they differ. No committed data: skipped (exit 77).
add_test(NAME results_pages_current
  COMMAND ${SAFEITE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/results_pages.py --check --root ${PROJECT_SOURCE_DIR})
set_tests_properties(map_stats results_pages_generator results_pages_current PROPERTIES LABELS unit TIMEOUT 300
  SKIP_RETURN_CODE 77)
# The benchmark pages (scripts/benchmark_md.py) on synthetic folders with known effects.
add_test(NAME benchmark_md
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_benchmark_md.py ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(benchmark_md PROPERTIES LABELS unit TIMEOUT 300)
# The tables of a reality-gap experiment (scripts/gap_md.py) on a synthetic folder with known figures.
add_test(NAME gap_md
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_gap_md.py ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(gap_md PROPERTIES LABELS unit TIMEOUT 120)
# The held-out benchmark's frozen defaults (docs/benchmark.md) against the code's, through the binary.
add_test(NAME benchmark_frozen_defaults
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_frozen_defaults.py $<TARGET_FILE:safe-ite>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(benchmark_frozen_defaults PROPERTIES LABELS cli TIMEOUT 60)
# scripts/slurm/ run as plain bash with a Slurm job's environment (no cluster): syntax, refusals,
# and maps -> 3 array tasks -> merge equal to the one-process experiment.
add_test(NAME slurm_scripts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_scripts.sh $<TARGET_FILE:safe-ite> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_scripts PROPERTIES LABELS cli TIMEOUT 300)
# scripts/slurm/ on a real one-node Slurm cluster (slurmctld, slurmd, munged from Debian) that the
# test starts on loopback and stops: an MPI map job, a 4-shard array and its merge, a requeued shard.
# Skipped (77) without the packages or root. RUN_SERIAL: its node has every core.
if(SAFEITE_WITH_MPI)  # its map job is an MPI job
  add_test(NAME slurm_cluster
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_cluster.sh $<TARGET_FILE:safe-ite> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_cluster PROPERTIES LABELS "slurm;mpi" TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()

# scripts/experiment_layout.py, the scripts' experiment folder, against the C++ ExperimentLayout's names.
add_test(NAME experiment_layout_py
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_experiment_layout.py ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(experiment_layout_py PROPERTIES LABELS unit TIMEOUT 60)

# Map-building curves (QD-score, coverage, best elite) over the maps of experiment folders.
add_test(NAME plot_map_curves
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_map_curves.py ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(plot_map_curves PROPERTIES LABELS unit TIMEOUT 60)
