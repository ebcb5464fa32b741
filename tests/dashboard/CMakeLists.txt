# The dashboard: its HTTP layer and views (unit), and the page in headless Chromium (browser).
safeite_add_test(NAME test_dashboard SOURCES test_log_follower.cpp test_server.cpp
                 LIBS safeite::dashboard LABELS unit)
target_link_libraries(test_dashboard PRIVATE PkgConfig::SAFEITE_HTTPLIB)

add_executable(dashboard_fixture dashboard_fixture.cpp)
target_link_libraries(dashboard_fixture PRIVATE safeite::ite safeite::options)

# The browser test (label `browser`, cmake/SafeIteOptions.cmake): Debian's chromium and
# chromium-driver driven by python3-selenium; skipped (exit 77) when they are not installed.
if(TARGET safe-ite AND SAFEITE_PYTHON)
  add_test(NAME dashboard_browser
    COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
            --safe-ite $<TARGET_FILE:safe-ite> --fixture $<TARGET_FILE:dashboard_fixture>
            --work ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(dashboard_browser PROPERTIES LABELS browser TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()
