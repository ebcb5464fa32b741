# `safe-ite experiment` and `safe-ite report` through the real binary (issue 6).
# Config validation through the binary: cli. The report's statistics against scipy (Python only):
# unit. The end-to-end runs (a tiny map built each time, 16 adaptations): slow.
safeite_add_test(NAME test_experiment_config SOURCES test_experiment_config.cpp experiment_test_util.cpp
  LIBS safeite::core LABELS cli TIMEOUT 120)
add_dependencies(test_experiment_config safe-ite)
safeite_add_test(NAME test_experiment SOURCES test_experiment.cpp experiment_test_util.cpp
  LIBS safeite::core nlohmann_json::nlohmann_json LABELS slow TIMEOUT 900)
add_dependencies(test_experiment safe-ite)
foreach(t test_experiment_config test_experiment)
  target_compile_definitions(${t} PRIVATE SAFEITE_PYTHON="${SAFEITE_PYTHON}")
endforeach()

add_test(NAME report_stats_match_scipy
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_stats.py ${PROJECT_SOURCE_DIR}/scripts/report.py
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(report_stats_match_scipy PROPERTIES LABELS unit TIMEOUT 120)

add_test(NAME hexapod_results_page
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_hexapod_md.py ${PROJECT_SOURCE_DIR}/scripts/hexapod_md.py
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(hexapod_results_page PROPERTIES LABELS unit TIMEOUT 60)

# The CLI's one Python script runner (apps/python_scripts.cpp) on scripts the test writes: unit.
safeite_add_test(NAME test_python_scripts SOURCES test_python_scripts.cpp ${PROJECT_SOURCE_DIR}/apps/python_scripts.cpp
  LIBS safeite::core LABELS unit)
target_include_directories(test_python_scripts PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_compile_definitions(test_python_scripts PRIVATE SAFEITE_PYTHON="${SAFEITE_PYTHON}")
