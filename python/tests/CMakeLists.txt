# pytest suites of the safeite module, run by CTest with Debian's interpreter and PYTHONPATH set to
# the build tree's package. Label `python` (cmake/SafeIteOptions.cmake); the speed-up test of the
# GIL release also carries `threads`.
find_program(SAFEITE_PYTEST_CHECK NAMES pytest-3 pytest)
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
if(_no_pytest)
  message(STATUS "safe-ite: no Python tests: ${Python_EXECUTABLE} lacks pytest or numpy (apt-get install python3-pytest python3-numpy)")
  return()
endif()
set(_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "SAFEITE_CLI=$<TARGET_FILE:safe-ite>"
         "SAFEITE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "SAFEITE_TEST_CACHE=${PROJECT_BINARY_DIR}/tests/python"
         "PYTHONDONTWRITEBYTECODE=1")
foreach(suite api bad_inputs cli_equal lifetimes gil interrupt)
  add_test(NAME python_${suite}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python_${suite} PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 300)
endforeach()
# The stub (.pyi) against the module: every public name in both, and mypy on the examples.
add_test(NAME python_stub COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_stub.py)
set_tests_properties(python_stub PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 300)
