#pragma once
// The desktop window of `safe-ite view` (GLFW): keys and mouse moves drive a MapViewer, which
// draws each frame; for a person at a desktop (docs/rendering.md).

#include <string>

#include "safeite/render/map_viewer.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::render {

struct MapWindowOptions {
  int width = 960, height = 720;
  std::string title;       // the window's title
  std::string keys;        // printed once the window is open ("safe-ite view: <keys>")
  int exit_after = 0;      // > 0: close after this many frames (scripted checks)
  std::string screenshot;  // with exit_after: the last frame to this PNG
};

// The display named by DISPLAY or WAYLAND_DISPLAY; RenderError (naming `safe-ite render` and
// xvfb-run) when there is none.
std::string desktop_display();

// Opens the window on `display` and plays `viewer` until q / esc, the window is closed, or
// exit_after frames. Keys: space, '.', ',', r, arrows, d, b (ViewerKey); left drag rotates, right
// drag or scroll zooms. RenderError if GLFW cannot open the display or a window.
void run_map_window(MapViewer& viewer, const sim::RobotModel& robot, const std::string& display,
                    const MapWindowOptions& options);

}  // namespace safeite::render
