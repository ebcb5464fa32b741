# Compiler warnings and sanitizer flags shared by every target.
add_library(safeite_options INTERFACE)
add_library(safeite::options ALIAS safeite_options)
target_compile_options(safeite_options INTERFACE -Wall -Wextra -Wpedantic)

if(SAFEITE_SANITIZE)
  string(REPLACE ";" "," _san "${SAFEITE_SANITIZE}")
  message(STATUS "safe-ite: building with -fsanitize=${_san}")
  add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${_san})
endif()

# safeite_add_library(NAME core SOURCES a.cpp b.cpp DEPS Eigen3::Eigen ...)
# Defines target safeite_<NAME>, alias safeite::<NAME>, public headers in
# src/<NAME>/include/safeite/<NAME>/.
function(safeite_add_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(tgt safeite_${ARG_NAME})
  add_library(${tgt} STATIC ${ARG_SOURCES})
  add_library(safeite::${ARG_NAME} ALIAS ${tgt})
  set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${ARG_NAME} OUTPUT_NAME safeite_${ARG_NAME})
  target_include_directories(${tgt} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(${tgt} PUBLIC ${ARG_DEPS} PRIVATE safeite::options ${ARG_PRIVATE_DEPS})
  set_property(GLOBAL APPEND PROPERTY SAFEITE_EXPORTED_TARGETS ${tgt})
endfunction()

# safeite_add_test(NAME test_gp_kernel SOURCES a.cpp LIBS safeite::gp LABELS unit)
# One GoogleTest binary, each TEST registered with CTest with the given label:
#   unit     fast, neither MuJoCo nor the safe-ite binary (library code; a few Python script checks);
#   cli      runs the safe-ite binary (tests/cli, tests/apps' config checks, tests/bad_inputs);
#   sim      MuJoCo through the sim library;
#   slow     > 20 s (end-to-end experiments, kill-and-resume, the installed package);
#   mpi      under mpirun;
#   threads  the threaded evaluators (also run under TSan).
# One more label is given by add_test directly: browser (tests/dashboard/browser_test.py, the
# dashboard in headless Chromium driven by python3-selenium; skipped when they are missing).
# render: headless OpenGL through EGL/Mesa, ffmpeg, Xvfb (docs/rendering.md).
# The pytest suites of the Python module (python/tests) carry the label python.
# slurm: scripts/slurm/ on a one-node Slurm cluster the test starts itself (tests/scripts/).
function(safeite_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main safeite::options)
  # tests/common/: helpers every test binary may use ("common/error_of.hpp").
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${ARG_NAME} PRIVATE
    SAFEITE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SAFEITE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # One label per test binary: gtest_discover_tests flattens a list of labels.
  list(LENGTH ARG_LABELS _n)
  if(NOT _n EQUAL 1)
    message(FATAL_ERROR "safeite_add_test(${ARG_NAME}): give exactly one label (unit, cli, sim, slow, mpi, threads or render)")
  endif()
  set(_labels ${ARG_LABELS})
  gtest_discover_tests(${ARG_NAME}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES LABELS "${_labels}" TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

# safeite_add_bench(NAME bench_gp SOURCES a.cpp LIBS safeite::gp)
function(safeite_add_bench)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} benchmark::benchmark safeite::options)
  target_compile_definitions(${ARG_NAME} PRIVATE SAFEITE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
