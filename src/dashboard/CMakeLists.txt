# `safe-ite dashboard`: a read-only local web server (cpp-httplib, Debian's libcpp-httplib-dev) for
# trial logs and experiment folders. Depends on ite and qd for the models and the map, and on bo
# for the feasibility threshold of the next proposal (the experiment folder's layout is core's
# ExperimentLayout); never on pipeline or MuJoCo.
# Debian builds it as a shared library whose header needs the library's own defines (pkg-config).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SAFEITE_HTTPLIB QUIET IMPORTED_TARGET GLOBAL cpp-httplib)
endif()
if(NOT SAFEITE_HTTPLIB_FOUND)
  message(FATAL_ERROR "safe-ite needs cpp-httplib, which was not found: apt-get install libcpp-httplib-dev pkg-config")
endif()

# The web assets, embedded into the library (the page works offline and needs no installed data).
set(_assets index.html dashboard.js dashboard.css
    vendor/vega.min.js vendor/vega-lite.min.js vendor/vega-embed.min.js)
set(_asset_paths "")
foreach(a IN LISTS _assets)
  list(APPEND _asset_paths ${CMAKE_CURRENT_SOURCE_DIR}/assets/${a})
endforeach()
set(_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
string(REPLACE ";" "," _asset_list "${_assets}")
add_custom_command(OUTPUT ${_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_assets_cpp} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/assets
          "-DFILES=${_asset_list}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${_asset_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the dashboard's web assets" VERBATIM)
# The vendored libraries are single literals far beyond ISO C++'s minimum string length.
set_source_files_properties(${_assets_cpp} PROPERTIES COMPILE_OPTIONS "-Wno-overlength-strings")

safeite_add_library(NAME dashboard
  SOURCES log_follower.cpp adaptation_view.cpp experiment_view.cpp server.cpp ${_assets_cpp}
  DEPS safeite::ite safeite::bo safeite::qd
  PRIVATE_DEPS PkgConfig::SAFEITE_HTTPLIB Threads::Threads)
target_include_directories(safeite_dashboard PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
