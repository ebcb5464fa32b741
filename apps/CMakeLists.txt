# The `safe-ite` CLI: main.cpp plus one cmd_*.cpp per area of subcommands, each parsing its flags
# and calling the libraries (the pipeline's code lives in src/pipeline).
file(GLOB SAFEITE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(safe-ite main.cpp gait_source.cpp clip.cpp python_scripts.cpp ${SAFEITE_COMMAND_SOURCES})

set(_app_libs safeite::core)
foreach(lib gp bo qd sim render ite pipeline dashboard)
  if(TARGET safeite::${lib})
    list(APPEND _app_libs safeite::${lib})
  endif()
endforeach()
target_link_libraries(safe-ite PRIVATE ${_app_libs} CLI11::CLI11 safeite::options)
# The Python scripts started at run time (report, heatmap, force plot; shown in the dependency diagram).
set_property(TARGET safe-ite APPEND PROPERTY SAFEITE_RUNTIME_DEPENDS scripts)
install(TARGETS safe-ite RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# The manual page, generated from `safe-ite --help` and --version plus docs/safe-ite.h2m (commands,
# files, environment). help2man is in scripts/setup's package list; without it there is no page.
# Installed gzip-compressed, as Debian policy asks (man reads it anywhere).
find_program(SAFEITE_HELP2MAN help2man)
find_program(SAFEITE_GZIP gzip)
if(SAFEITE_HELP2MAN AND SAFEITE_GZIP)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1.gz
    COMMAND ${SAFEITE_HELP2MAN} --no-info --no-discard-stderr --section 1
            --name "safety-aware robot damage recovery" --include ${PROJECT_SOURCE_DIR}/docs/safe-ite.h2m
            --output ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1 $<TARGET_FILE:safe-ite>
    COMMAND ${SAFEITE_GZIP} -9nf ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1
    DEPENDS safe-ite ${PROJECT_SOURCE_DIR}/docs/safe-ite.h2m VERBATIM)
  add_custom_target(safe-ite-manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1.gz)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/safe-ite.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(STATUS "help2man not found: no manual page is built (apt-get install help2man)")
endif()
