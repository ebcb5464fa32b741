# The `safe-ite` CLI: main.cpp plus one cmd_*.cpp per area of subcommands, each parsing its flags
# and calling the libraries (the pipeline's code lives in src/pipeline).
file(GLOB SAFEITE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(safe-ite main.cpp ${SAFEITE_COMMAND_SOURCES})
find_package(CLI11 REQUIRED)
set(_app_libs safeite::core)
foreach(lib gp bo qd sim ite pipeline)
  if(TARGET safeite::${lib})
    list(APPEND _app_libs safeite::${lib})
  endif()
endforeach()
target_link_libraries(safe-ite PRIVATE ${_app_libs} CLI11::CLI11 safeite::options)
target_compile_definitions(safe-ite PRIVATE SAFEITE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFEITE_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/safe-ite")
install(TARGETS safe-ite RUNTIME DESTINATION bin)
