# The installed tool run by name from PATH, through a symlink and by a relative path, with the
# source tree hidden (tests/install/installed_tool.sh): slow, since it runs the quick experiment;
# skipped (exit 77) where no private mount namespace can be made. The last argument is the data
# folder of the configured prefix, hidden too when it exists.
add_test(NAME installed_tool COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_tool.sh ${PROJECT_BINARY_DIR}
                                     ${PROJECT_SOURCE_DIR} 2 ${CMAKE_INSTALL_FULL_DATADIR}/safe-ite)
set_tests_properties(installed_tool PROPERTIES LABELS slow TIMEOUT 900 SKIP_RETURN_CODE 77)

