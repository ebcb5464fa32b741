# The `safe-ite` CLI: main.cpp plus one cmd_*.cpp per area of subcommands.
file(GLOB SAFEITE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(safe-ite main.cpp map_build.cpp map_builder.cpp adaptation.cpp sim_robot.cpp experiment.cpp ${SAFEITE_COMMAND_SOURCES})

set(_app_libs safeite::core)
foreach(lib gp bo qd sim ite dashboard)
  if(TARGET safeite::${lib})
    list(APPEND _app_libs safeite::${lib})
  endif()
endforeach()
if(TARGET safeite::qd_mpi)
  list(APPEND _app_libs safeite::qd_mpi)
  target_compile_definitions(safe-ite PRIVATE SAFEITE_HAVE_MPI=1)
endif()
target_link_libraries(safe-ite PRIVATE ${_app_libs} CLI11::CLI11 safeite::options)
install(TARGETS safe-ite RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# The manual page, generated from `safe-ite --help` and --version plus docs/safe-ite.h2m (commands,
# files, environment). help2man is in scripts/setup's package list; without it there is no page.
find_program(SAFEITE_HELP2MAN help2man)
if(SAFEITE_HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1
    COMMAND ${SAFEITE_HELP2MAN} --no-info --no-discard-stderr --section 1
            --name "safety-aware robot damage recovery" --include ${PROJECT_SOURCE_DIR}/docs/safe-ite.h2m
            --output ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1 $<TARGET_FILE:safe-ite>
    DEPENDS safe-ite ${PROJECT_SOURCE_DIR}/docs/safe-ite.h2m VERBATIM)
  add_custom_target(safe-ite-manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(STATUS "help2man not found: no manual page is built (apt-get install help2man)")
endif()
