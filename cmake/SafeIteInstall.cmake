# Installs the libraries, headers and a CMake package config so that another
# project can `find_package(safe-ite)` and link `safeite::ite`, `safeite::gp`, ...
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_targets GLOBAL PROPERTY SAFEITE_EXPORTED_TARGETS)
install(TARGETS safeite_options ${_targets} EXPORT safe-iteTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(lib IN LISTS SAFEITE_LIBS)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${lib}/include)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
install(EXPORT safe-iteTargets NAMESPACE safeite:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safe-ite)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/safe-iteConfig.cmake.in
  ${PROJECT_BINARY_DIR}/safe-iteConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safe-ite)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/safe-iteConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/safe-iteConfig.cmake ${PROJECT_BINARY_DIR}/safe-iteConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/safe-ite)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/configs
  DESTINATION ${CMAKE_INSTALL_DATADIR}/safe-ite)
