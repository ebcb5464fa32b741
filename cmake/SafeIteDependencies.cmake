# Every external dependency, found once, each with the Debian package that provides it, so that a
# missing one stops the configure with the command that fixes it (scripts/setup installs them all).

# safeite_require(PACKAGE DEBIAN_PACKAGE [find_package arguments...])
macro(safeite_require _pkg _deb)
  find_package(${_pkg} ${ARGN} QUIET)
  if(NOT ${_pkg}_FOUND)
    message(FATAL_ERROR "safe-ite needs ${_pkg}, which was not found: apt-get install ${_deb} "
                        "(or run ./scripts/setup, which installs every dependency)")
  endif()
endmacro()

safeite_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
safeite_require(yaml-cpp libyaml-cpp-dev)
safeite_require(nlohmann_json nlohmann-json3-dev 3)
safeite_require(spdlog libspdlog-dev)
safeite_require(HDF5 libhdf5-dev COMPONENTS CXX)
# Header-only kd-tree of the CVT archives' nearest-centroid lookup (src/qd/cvt.cpp).
safeite_require(nanoflann libnanoflann-dev)
find_package(Threads REQUIRED)

if(SAFEITE_WITH_SIM)
  # mujocoConfig.cmake calls find_dependency(OpenGL), but Debian's libmujoco-dev does not depend on
  # the GL headers: check them first, or the error would come from inside MuJoCo's package.
  set(OpenGL_GL_PREFERENCE GLVND)
  find_package(OpenGL QUIET)
  if(NOT OpenGL_FOUND)
    message(FATAL_ERROR "MuJoCo's CMake package needs the OpenGL headers and libraries: apt-get install libgl-dev")
  endif()
  safeite_require(mujoco libmujoco-dev)
  safeite_require(CLI11 libcli11-dev)
endif()

if(SAFEITE_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "SAFEITE_WITH_MPI=ON but no MPI was found: apt-get install libopenmpi-dev openmpi-bin "
                        "(or configure with -DSAFEITE_WITH_MPI=OFF)")
  endif()
endif()

if(SAFEITE_WITH_DDS)
  # Only CycloneDDS's headers and its IDL compiler: libddsc is opened at run time (src/dds/link.cpp).
  find_path(SAFEITE_DDS_INCLUDE_DIRS dds/dds.h)
  find_program(SAFEITE_IDLC idlc)
  if(NOT SAFEITE_DDS_INCLUDE_DIRS OR NOT SAFEITE_IDLC)
    message(FATAL_ERROR "SAFEITE_WITH_DDS=ON needs CycloneDDS's headers and idlc: apt-get install cyclonedds-dev "
                        "cyclonedds-tools (or run ./scripts/setup; or configure with -DSAFEITE_WITH_DDS=OFF)")
  endif()
endif()

if(SAFEITE_BUILD_TESTS)
  safeite_require(GTest "libgtest-dev libgmock-dev")
endif()
if(SAFEITE_BUILD_BENCH)
  safeite_require(benchmark libbenchmark-dev)
endif()
