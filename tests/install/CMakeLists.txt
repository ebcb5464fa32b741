# The installed tool run by name from PATH, through a symlink and by a relative path, with the
# source tree hidden (tests/install/installed_tool.sh): slow, since it runs the quick experiment;
# skipped (exit 77) where no private mount namespace can be made. The last argument is the data
# folder of the configured prefix, hidden too when it exists.
add_test(NAME installed_tool COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_tool.sh ${PROJECT_BINARY_DIR}
                                     ${PROJECT_SOURCE_DIR} 2 ${CMAKE_INSTALL_FULL_DATADIR}/safe-ite)
set_tests_properties(installed_tool PROPERTIES LABELS slow TIMEOUT 900 SKIP_RETURN_CODE 77)

# cpack refuses a build configured for another prefix than the package's /usr, before it installs
# anything (cmake/SafeItePackagePrefix.cmake): the check itself both ways, and cpack on this build
# when it is an ordinary one (prefix /usr/local), as a user would run it.
set(_prefix_check ${PROJECT_SOURCE_DIR}/cmake/SafeItePackagePrefix.cmake)
add_test(NAME cpack_prefix_accepts_usr
  COMMAND ${CMAKE_COMMAND} -DCPACK_GENERATOR=DEB -DCPACK_PACKAGING_INSTALL_PREFIX=/usr
          -DCPACK_SAFEITE_BUILD_PREFIX=/usr -P ${_prefix_check})
add_test(NAME cpack_prefix_refuses_usr_local
  COMMAND ${CMAKE_COMMAND} -DCPACK_GENERATOR=DEB -DCPACK_PACKAGING_INSTALL_PREFIX=/usr
          -DCPACK_SAFEITE_BUILD_PREFIX=/usr/local -P ${_prefix_check})
# the message, however CMake wraps its lines
set(_refusal "configured[ \n]+for[ \n]+CMAKE_INSTALL_PREFIX=[^ \n]+,.*configure[ \n]+with[ \n]+-DCMAKE_INSTALL_PREFIX=/usr")
set_tests_properties(cpack_prefix_refuses_usr_local PROPERTIES PASS_REGULAR_EXPRESSION "${_refusal}")
set(_cpack_tests cpack_prefix_accepts_usr cpack_prefix_refuses_usr_local)
if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  add_test(NAME cpack_refuses_this_build
    COMMAND ${CMAKE_CPACK_COMMAND} -G DEB --config ${PROJECT_BINARY_DIR}/CPackConfig.cmake
            -B ${CMAKE_CURRENT_BINARY_DIR}/cpack_refusal)
  set_tests_properties(cpack_refuses_this_build PROPERTIES
    PASS_REGULAR_EXPRESSION "${_refusal}" FAIL_REGULAR_EXPRESSION "package: .* generated")
  list(APPEND _cpack_tests cpack_refuses_this_build)
endif()
set_tests_properties(${_cpack_tests} PROPERTIES LABELS unit TIMEOUT 60)
