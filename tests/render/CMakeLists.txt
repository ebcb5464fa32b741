# Headless rendering (label `render`: needs Mesa's EGL + software OpenGL, ffmpeg, and Xvfb for the
# viewer test; scripts/setup installs them). Small sizes and few frames keep them to seconds.
safeite_add_test(NAME test_render SOURCES test_render.cpp test_map_viewer.cpp LIBS safeite::render LABELS render)
safeite_add_test(NAME test_render_cli SOURCES test_render_cli.cpp
                 LIBS safeite::render safeite::qd nlohmann_json::nlohmann_json LABELS render TIMEOUT 600)
add_dependencies(test_render_cli safe-ite)
target_include_directories(test_render_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(test_render_cli PRIVATE SAFEITE_PYTHON_FOR_TESTS="${SAFEITE_PYTHON}")
# The clip's options and checks: no OpenGL, no ffmpeg (unit).
safeite_add_test(NAME test_clip_options SOURCES test_clip_options.cpp LIBS safeite::render LABELS unit)
