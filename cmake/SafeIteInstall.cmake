# Installs safe-ite in the Filesystem Hierarchy Standard layout (GNUInstallDirs):
#   bin/safe-ite                          the CLI                                  (component runtime)
#   share/safe-ite/{models,configs,experiments,scripts}  built-in robots, presets, Python report scripts
#   share/safe-ite/{dds,ros2}             the DDS link's IDL and its ROS 2 message package
#   share/doc/safe-ite/                   README, CHANGELOG, docs/                 (runtime)
#   share/man/man1/safe-ite.1             the manual page, when help2man is installed (runtime)
#   include/, lib/, lib/cmake/safe-ite/   headers, static libraries, CMake package (component dev)
# The installed binary finds share/safe-ite relative to itself (src/core/data_dir.cpp), so a
# prefix can be moved. cmake/SafeItePackage.cmake turns the two components into .deb packages.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_targets GLOBAL PROPERTY SAFEITE_EXPORTED_TARGETS)
install(TARGETS safeite_options ${_targets} EXPORT safe-iteTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(lib IN LISTS SAFEITE_LIBS)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${lib}/include)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
            COMPONENT dev)
  endif()
endforeach()
install(EXPORT safe-iteTargets NAMESPACE safeite:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safe-ite
        COMPONENT dev)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/safe-iteConfig.cmake.in
  ${PROJECT_BINARY_DIR}/safe-iteConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safe-ite)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/safe-iteConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/safe-iteConfig.cmake ${PROJECT_BINARY_DIR}/safe-iteConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safe-ite COMPONENT dev)

# Data the CLI reads at run time: the same folder names as in the source tree, so that relative
# paths inside them (a preset's ../configs/..., a robot's ../models/...) hold in both places.
set(SAFEITE_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/safe-ite)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/experiments
  DESTINATION ${SAFEITE_INSTALL_DATADIR} COMPONENT runtime)
# The Python scripts the CLI runs (report, heatmap, results page) and the user-facing tools
# (bridge example, archive converter). gp_reference.py only regenerates test data: not installed.
# Those with a #! line are programs; the others are modules they import.
file(GLOB _scripts ${PROJECT_SOURCE_DIR}/scripts/*.py)
list(FILTER _scripts EXCLUDE REGEX "/gp_reference\\.py$")
foreach(_script IN LISTS _scripts)
  file(STRINGS ${_script} _first LIMIT_COUNT 1)
  if(_first MATCHES "^#!")
    install(PROGRAMS ${_script} DESTINATION ${SAFEITE_INSTALL_DATADIR}/scripts COMPONENT runtime)
  else()
    install(FILES ${_script} DESTINATION ${SAFEITE_INSTALL_DATADIR}/scripts COMPONENT runtime)
  endif()
endforeach()
# The Slurm job scripts (docs/cluster.md): templates a user copies or submits as they are.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/slurm DESTINATION ${SAFEITE_INSTALL_DATADIR}/scripts
        USE_SOURCE_PERMISSIONS COMPONENT runtime)
# The DDS robot link's messages (docs/ros2.md): the IDL safe-ite is built from, and the same
# messages as a ROS 2 interface package to colcon-build in a ROS 2 workspace.
install(FILES ${PROJECT_SOURCE_DIR}/src/dds/idl/safe_ite_msgs.idl DESTINATION ${SAFEITE_INSTALL_DATADIR}/dds
        COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/ros2/safe_ite_msgs DESTINATION ${SAFEITE_INSTALL_DATADIR}/ros2
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs COMPONENT runtime
  PATTERN "*.1" EXCLUDE PATTERN "*.h2m" EXCLUDE)
