cmake_minimum_required(VERSION 3.22)
project(safe-ite VERSION 0.2.0 DESCRIPTION "Safety-aware robot damage recovery" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The libraries gp, bo, qd and ite (ite_robot and ite) never need MuJoCo: with
# SAFEITE_WITH_SIM=OFF they build and test on their own.
option(SAFEITE_WITH_SIM "Build the MuJoCo-based library sim and the safe-ite CLI (apps)" ON)
option(SAFEITE_WITH_MPI "Build the MPI evaluation backend" ON)
option(SAFEITE_WITH_DDS "Build the DDS robot link (--robot-mode dds, serve-robot --dds; CycloneDDS)" ON)
option(SAFEITE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SAFEITE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SAFEITE_BUILD_FUZZ "Build the libFuzzer targets (clang only, see scripts/fuzz)" OFF)
set(SAFEITE_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address;undefined' or 'thread'")

# The git commit the build was configured from, for provenance (`safe-ite --version`, the
# experiment's timing.json). CMake re-runs when HEAD moves (commit, checkout, reset); uncommitted
# edits are not tracked. Empty outside a git checkout.
set(SAFEITE_GIT_COMMIT "")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/.git)
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${CMAKE_CURRENT_SOURCE_DIR} rev-parse HEAD
                    OUTPUT_VARIABLE SAFEITE_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    foreach(f HEAD logs/HEAD)
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/.git/${f})
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/.git/${f})
      endif()
    endforeach()
  endif()
endif()

# ccache as the compiler launcher when present: a second setup, and CI's Release, sanitizer and fuzz
# builds of the same sources, recompile only what changed. A launcher given by the user wins.
option(SAFEITE_CCACHE "Use ccache as the compiler launcher when it is installed" ON)
if(SAFEITE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(SAFEITE_CCACHE_PROGRAM ccache)
  if(SAFEITE_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${SAFEITE_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${SAFEITE_CCACHE_PROGRAM})
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)   # before the subdirectories: their install rules use CMAKE_INSTALL_*DIR
include(SafeIteOptions)

include(SafeIteDependencies)

# Python with numpy/matplotlib/h5py (Debian's interpreter, not a pyenv one).
find_program(SAFEITE_PYTHON NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
if(NOT SAFEITE_PYTHON)
  find_program(SAFEITE_PYTHON NAMES python3)
endif()

set(SAFEITE_LIBS core gp bo qd)
if(SAFEITE_WITH_SIM)
  list(APPEND SAFEITE_LIBS sim render)
endif()
list(APPEND SAFEITE_LIBS ite)
if(SAFEITE_WITH_DDS)
  list(APPEND SAFEITE_LIBS dds)   # the DDS link to a robot, beside ite's bridge (docs/ros2.md)
endif()
if(SAFEITE_WITH_SIM)
  list(APPEND SAFEITE_LIBS pipeline)   # between the libraries and the CLI; needs the simulator
  list(APPEND SAFEITE_LIBS dashboard)
endif()
foreach(lib IN LISTS SAFEITE_LIBS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${lib}/CMakeLists.txt)
    add_subdirectory(src/${lib})
  endif()
endforeach()

if(SAFEITE_WITH_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(apps)
endif()

# The safeite Python module (pybind11, python/), for Debian's /usr/bin/python3: SAFEITE_WITH_PYTHON.
if(SAFEITE_WITH_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  if(SAFEITE_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(python)
endif()

if(SAFEITE_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(SAFEITE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SAFEITE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

include(SafeIteInstall)
include(SafeItePackage)
include(SafeIteDependencyGraph)   # docs/dependencies.dot from the targets above (after all of them)
