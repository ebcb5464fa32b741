# The robot-facing half (safeite::ite_robot alone: it must not need the GP code).
safeite_add_test(NAME test_ite_robot
  SOURCES
    test_protocol.cpp
    test_bridge_robot.cpp
    test_manual_robot.cpp
    test_robustness.cpp
    test_trial_log_reader.cpp
  LIBS safeite::ite_robot
  LABELS unit)
# Stopping rules, summaries and the trial log with its summary line.
safeite_add_test(NAME test_ite
  SOURCES
    test_trial_log.cpp
    test_revalidation.cpp
    test_stopping.cpp
    test_summary.cpp
    test_algorithm_registry.cpp
  LIBS safeite::ite
  LABELS unit)
# The example bridge must run with a plain python3; prefer the one CMake found.
if(SAFEITE_PYTHON)
  set(_ite_python ${SAFEITE_PYTHON})
else()
  set(_ite_python python3)
endif()
foreach(t test_ite_robot test_ite)
  target_compile_definitions(${t} PRIVATE
    SAFEITE_ITE_PYTHON="${_ite_python}"
    SAFEITE_ITE_EXAMPLE_BRIDGE="${CMAKE_CURRENT_SOURCE_DIR}/../../scripts/example_bridge.py"
    SAFEITE_ITE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/ite")
endforeach()

# The adaptation algorithms on synthetic maps; IT&E's and MO-IT&E's choices against a reference GP and
# EHVI written in the test (test_adapter_reference.cpp); the baselines and ablations against choices
# recomputed from their logs (test_baselines.cpp).
safeite_add_test(NAME test_adapter SOURCES test_adapter.cpp test_adapter_reference.cpp test_baselines.cpp test_site_multi.cpp LIBS safeite::ite
                 LABELS unit)
