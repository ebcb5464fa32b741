#include "safeite/render/map_window.hpp"

#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "safeite/render/gl_context.hpp"
#include "safeite/render/image.hpp"
#include "safeite/render/scene_renderer.hpp"

namespace safeite::render {

namespace {

// What the callbacks reach through the window's user pointer.
struct WindowState {
  MapViewer* viewer = nullptr;
  double x = 0, y = 0;  // the cursor's last position
};

// GLFW's keys as the viewer's commands (q / esc close the window in the key callback).
void press(MapViewer& viewer, int key) {
  static const std::pair<int, ViewerKey> kBindings[] = {
      {GLFW_KEY_SPACE, ViewerKey::kPlayPause},  {GLFW_KEY_PERIOD, ViewerKey::kFrameForward},
      {GLFW_KEY_COMMA, ViewerKey::kFrameBack},  {GLFW_KEY_R, ViewerKey::kRestart},
      {GLFW_KEY_UP, ViewerKey::kNextDimension}, {GLFW_KEY_DOWN, ViewerKey::kPreviousDimension},
      {GLFW_KEY_RIGHT, ViewerKey::kNextCell},   {GLFW_KEY_LEFT, ViewerKey::kPreviousCell},
      {GLFW_KEY_D, ViewerKey::kToggleDamage},   {GLFW_KEY_B, ViewerKey::kBestCell}};
  for (const auto& [glfw_key, command] : kBindings) {
    if (key == glfw_key) viewer.key(command);
  }
}

void set_callbacks(GLFWwindow* window, WindowState& state) {
  glfwSetWindowUserPointer(window, &state);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_RELEASE) return;
    if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q) glfwSetWindowShouldClose(w, GLFW_TRUE);
    press(*static_cast<WindowState*>(glfwGetWindowUserPointer(w))->viewer, key);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    auto* m = static_cast<WindowState*>(glfwGetWindowUserPointer(w));
    if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) m->viewer->rotate(x - m->x, y - m->y);
    if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS)
      m->viewer->zoom(std::exp(0.005 * (y - m->y)));
    m->x = x, m->y = y;
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    static_cast<WindowState*>(glfwGetWindowUserPointer(w))->viewer->zoom(std::exp(-0.1 * dy));
  });
}

}  // namespace

std::string desktop_display() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0'))
    throw RenderError(
        "view needs a desktop: no display (DISPLAY is not set); on a headless machine use "
        "`safe-ite render`, or run under xvfb-run");
  return display ? display : "";
}

void run_map_window(MapViewer& viewer, const sim::RobotModel& robot, const std::string& display,
                    const MapWindowOptions& o) {
  if (glfwInit() != GLFW_TRUE) throw RenderError("view: GLFW cannot open the display '" + display + "'");
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (window == nullptr) throw RenderError("view: cannot create an OpenGL window on this display");
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  SceneRenderer renderer(*robot.model(), font_scale_for(o.height));
  WindowState state{&viewer};
  set_callbacks(window, state);

  std::printf("safe-ite view: %s\n", o.keys.c_str());
  for (int shown = 0; !glfwWindowShouldClose(window); ++shown) {
    if (o.exit_after > 0 && shown >= o.exit_after) break;
    viewer.tick();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    const mjrRect viewport{0, 0, fw, fh};
    viewer.draw(renderer, viewport);
    if (!o.screenshot.empty() && o.exit_after > 0 && shown + 1 == o.exit_after)
      write_png(o.screenshot, renderer.read(viewport));
    glfwSwapBuffers(window);
    glfwPollEvents();
  }
  glfwDestroyWindow(window);
}

}  // namespace safeite::render
