# safeite::render: videos and stills of gaits with MuJoCo's renderer on a headless OpenGL context
# (EGL, Mesa's software rasterizer), encoded by ffmpeg; force and gait-diagram plots. libEGL is
# opened at run time (dlopen), so only its headers are needed here and the binary starts without it.
find_path(SAFEITE_EGL_INCLUDE_DIR EGL/egl.h)
if(NOT SAFEITE_EGL_INCLUDE_DIR)
  message(FATAL_ERROR "safe-ite render needs the EGL headers: apt-get install libegl-dev")
endif()
find_package(PNG)
if(NOT PNG_FOUND)
  message(FATAL_ERROR "safe-ite render writes PNG files with libpng: apt-get install libpng-dev")
endif()
# `safe-ite view`'s window (map_window.cpp) uses GLFW, a small shared library: no display is opened
# unless a window is asked for, so headless machines only need the package installed.
find_package(glfw3 3.3 QUIET)
if(NOT glfw3_FOUND)
  message(FATAL_ERROR "safe-ite view needs GLFW: apt-get install libglfw3-dev")
endif()
safeite_add_library(NAME render
  SOURCES gl_context.cpp recording.cpp image.cpp scene_renderer.cpp frame_writer.cpp gait_plot.cpp
          gait_video.cpp gait_clip.cpp clip_options.cpp map_viewer.cpp map_window.cpp
  DEPS safeite::sim safeite::qd
  PRIVATE_DEPS PNG::PNG glfw ${CMAKE_DL_LIBS})
target_include_directories(safeite_render PRIVATE ${SAFEITE_EGL_INCLUDE_DIR})
# Not linked, but needed at run time (the dependency diagram, cmake/SafeIteDependencyGraph.cmake).
set_property(TARGET safeite_render APPEND PROPERTY SAFEITE_RUNTIME_DEPENDS EGL ffmpeg)
