find_package(spdlog REQUIRED)
configure_file(include/safeite/core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/safeite/core/version.hpp @ONLY)
safeite_add_library(NAME core
  SOURCES rng.cpp config.cpp io.cpp log.cpp progress.cpp stats.cpp
  DEPS yaml-cpp nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads)
target_include_directories(safeite_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/safeite/core/version.hpp DESTINATION include/safeite/core)
