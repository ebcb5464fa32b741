# pytest suites of the safeite module and of the scripts that read maps and trial logs
# (test_map_scripts, test_trial_log), run by CTest with Debian's interpreter and PYTHONPATH set to
# the build tree's package. Label `python` (cmake/SafeIteOptions.cmake).
# Skips are reported as skips: a suite whose tests were all skipped exits 77 (conftest.py), declared
# as SKIP_RETURN_CODE; a suite that collects no test exits 5, a failure. The GIL speed-up test,
# which skips on a busy or one-core machine, is a CTest test of its own so that its skip shows.
find_program(SAFEITE_PYTEST_CHECK NAMES pytest-3 pytest)
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
if(_no_pytest)
  message(STATUS "safe-ite: no Python tests: ${Python_EXECUTABLE} lacks pytest or numpy (apt-get install python3-pytest python3-numpy)")
  return()
endif()
set(_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "SAFEITE_CLI=$<TARGET_FILE:safe-ite>"
         "SAFEITE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "SAFEITE_TEST_CACHE=${PROJECT_BINARY_DIR}/tests/python"
         "PYTHONDONTWRITEBYTECODE=1")
set(_pytest ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider)
# (test_stub: the stub (.pyi) against the module, every public name in both, and mypy on the examples.)
foreach(suite api bad_inputs cli_equal lifetimes interrupt stub map_scripts trial_log)
  add_test(NAME python_${suite} COMMAND ${_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
endforeach()
add_test(NAME python_gil COMMAND ${_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_gil.py -k "not speed_up")
add_test(NAME python_gil_speed_up COMMAND ${_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_gil.py -k speed_up)
foreach(suite api bad_inputs cli_equal lifetimes interrupt stub map_scripts trial_log gil gil_speed_up)
  set_tests_properties(python_${suite} PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()
