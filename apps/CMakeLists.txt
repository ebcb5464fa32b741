# The `safe-ite` CLI: main.cpp plus one cmd_*.cpp per area of subcommands.
file(GLOB SAFEITE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(safe-ite main.cpp map_build.cpp map_builder.cpp adaptation.cpp sim_robot.cpp experiment.cpp gait_source.cpp ${SAFEITE_COMMAND_SOURCES})
find_package(CLI11 REQUIRED)
set(_app_libs safeite::core)
foreach(lib gp bo qd sim render ite)
  if(TARGET safeite::${lib})
    list(APPEND _app_libs safeite::${lib})
  endif()
endforeach()
if(TARGET safeite::qd_mpi)
  list(APPEND _app_libs safeite::qd_mpi)
  target_compile_definitions(safe-ite PRIVATE SAFEITE_HAVE_MPI=1)
endif()
# `safe-ite view` opens a window with GLFW (linked: a small shared library; no display is opened
# unless `view` runs, so headless machines only need the package installed).
find_package(glfw3 3.3 QUIET)
if(NOT glfw3_FOUND)
  message(FATAL_ERROR "safe-ite view needs GLFW: apt-get install libglfw3-dev")
endif()
target_link_libraries(safe-ite PRIVATE ${_app_libs} CLI11::CLI11 safeite::options glfw)
target_compile_definitions(safe-ite PRIVATE SAFEITE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFEITE_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/safe-ite")
install(TARGETS safe-ite RUNTIME DESTINATION bin)
