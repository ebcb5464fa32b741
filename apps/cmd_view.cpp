// `safe-ite view MAP`: an interactive window (GLFW, render::run_map_window) on a map's gaits, for a
// person at a desktop.
// Keys (also in `safe-ite view --help` and docs/rendering.md):
//   space pause/play   . / ,  one frame forward/back (pauses)   r restart
//   up/down choose a descriptor dimension   right/left  the next filled cell along it (+/-)
//   d toggle the damage   b the best cell   q / esc quit
//   mouse: left drag rotates, right drag or scroll zooms (the camera keeps tracking the torso)

#include <cstdio>
#include <memory>
#include <string>

#include "command.hpp"
#include "gait_source.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#include "safeite/pipeline/map_robot.hpp"
#include "safeite/render/gait_video.hpp"
#include "safeite/render/map_viewer.hpp"
#include "safeite/render/map_window.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot_model.hpp"

namespace {

using namespace safeite;

constexpr const char* kKeys =
    "space pause/play, '.'/',' one frame forward/back, r restart, up/down choose a descriptor dimension,\n"
    "right/left next filled cell along it, d toggle the damage, b best cell, q/esc quit;\n"
    "mouse: left drag rotates, right drag or scroll zooms";

struct ViewOptions {
  std::string map;
  std::int64_t cell = -1;
  std::string robot;
  std::string damage;
  std::string gap;
  std::uint64_t seed = 0;
  double seconds = 0.0;
  std::string size = "960x720";
  int exit_after = 0;
  std::string screenshot;
};

void run_view(const ViewOptions& o) {
  render::MapWindowOptions window;
  render::parse_size(o.size, "--size", window.width, window.height);
  const pipeline::MapForAdaptation map = pipeline::load_map_for_adaptation(o.map);
  const sim::RobotModel robot = pipeline::load_robot_for(map, o.robot, nullptr);
  const std::string damage_name = !o.damage.empty()              ? o.damage
                                  : robot.damage_names().empty() ? "intact"
                                                                 : robot.damage_names().front();
  // every input checked before the window needs a display
  render::MapViewer viewer(
      {o.map, &map.file->archive, map.episode_duration, map.threshold, map.threshold_measure}, robot,
      sim::Damage::named(robot, damage_name, o.gap, o.seed), o.cell, o.seconds);
  const std::string display = render::desktop_display();
  std::printf("view: %s: %s; 'd': %s\n", o.map.c_str(), viewer.condition(false).c_str(),
              viewer.condition(true).c_str());
  window.title = "safe-ite view: " + o.map;
  window.keys = kKeys;
  window.exit_after = o.exit_after;
  window.screenshot = o.screenshot;
  render::run_map_window(viewer, robot, display, window);
}

void setup_view(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      std::string(
          "Interactive window on a map's gaits (needs a display; headless: `safe-ite render`).\nKeys: ") +
          kKeys);
  cmd->add_option("map", o->map, "Map file (HDF5) written by `safe-ite map build`")->required();
  cmd->add_option("--cell", o->cell, "First cell to play (default: the best)")
      ->transform(app::in_range<std::int64_t>(app::cell_range()));
  cmd->add_option("--robot", o->robot, "Robot: a YAML file or a built-in name (default: the map's)")
      ->transform(app::builtin_or_file("configs"));
  cmd->add_option("--damage", o->damage, "Damage toggled with 'd' (default: the robot's first named damage)");
  cmd->add_option(
      "--gap", o->gap,
      "Reality-gap profile, on with and without the damage: a built-in one of the robot\n"
      "(gap-easy, gap-medium, gap-hard, gap-steps), 'nominal' or a profile YAML file, drawn from --seed");
  cmd->add_option("--seed", o->seed, "With --gap: the seed of the profile's draw (as `adapt --seed`)")
      ->transform(app::in_range<std::uint64_t>(limits::seed()))
      ->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "Episode length in s (default: the map's)")
      ->transform(app::in_range<double>(sim::episode_seconds()));
  cmd->add_option("--size", o->size, "Window size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--exit-after", o->exit_after, "Close after this many frames (for scripted checks)")
      ->transform(app::in_range<int>(Range::count(1, 1e9)));
  cmd->add_option("--screenshot", o->screenshot, "With --exit-after: save the last frame to this PNG");
  cmd->callback([o] { run_view(*o); });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 56, setup_view);
