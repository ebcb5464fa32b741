// `safe-ite render`: a video (MP4, GIF) or still (PNG) of one gait, rendered headless (EGL,
// software OpenGL) and encoded by ffmpeg; docs/rendering.md.
//
//   safe-ite render --map map.h5 --best --out best.mp4
//   safe-ite render --log run.jsonl --best-safe --compare --strip --out run.gif
//   safe-ite render --params 0.5,... --damage locked_hip --out still.png --seconds 2

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "gait_source.hpp"
#include "python_scripts.hpp"
#include "safeite/pipeline/gait_source.hpp"
#include "safeite/render/gait_clip.hpp"
#include "safeite/render/recording.hpp"
#include "safeite/sim/damage.hpp"

namespace {

using namespace safeite;

struct RenderOptions {
  pipeline::GaitSourceOptions source;
  std::string out = "gait.mp4";
  double seconds = 0.0;
  double fps = 30.0;
  std::string size = "640x480";
  bool compare = false;
  bool strip = false;
  bool quiet = false;
};

void run_render(const RenderOptions& o) {
  render::GaitVideoRequest request;
  render::parse_size(o.size, "--size", request.width, request.height);
  const pipeline::Gait gait = pipeline::resolve_gait(o.source);
  request.record = {o.seconds > 0 ? o.seconds : gait.seconds, o.fps};
  request.compare = o.compare;
  request.strip = o.strip;
  request.label = gait.label;
  request.threshold = gait.threshold;
  request.scripts = &app::python_scripts();
  const render::GaitVideo video =
      render::render_gait_video(gait.robot, sim::Damage::named(gait.robot, gait.damage).with_gap(gait.gap),
                                gait.params, request, o.out);
  if (!o.quiet) std::cout << render::gait_video_text(video, o.out);
}

void setup_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render one gait to a video or still, with no display and no GPU (EGL + Mesa software OpenGL,\n"
      "ffmpeg for MP4/GIF). The camera tracks the torso; the overlay shows time, speed so far and the\n"
      "safety measure against the map's threshold. Gait: --params, --map MAP --cell N|--best, or\n"
      "--log LOG --trial K|--best-safe, or --reference. docs/rendering.md.");
  app::add_gait_source_options(*cmd, o->source);
  cmd->add_option("--out", o->out, "Output file: .mp4, .gif, or .png (one still: the last frame)")
      ->capture_default_str();
  cmd->add_option("--seconds", o->seconds,
                  "Episode length in s (default: the map's or log's, else the robot file's)")
      ->transform(app::in_range<double>(render::recording_seconds()));
  cmd->add_option("--fps", o->fps, "Frames per second")
      ->transform(app::in_range<double>(render::recording_fps()))
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Size of each view, WIDTHxHEIGHT pixels")->capture_default_str();
  cmd->add_flag("--compare", o->compare, "The intact and the damaged robot side by side, same controller");
  cmd->add_flag("--strip", o->strip,
                "Add the contact-force and footfall plot under each view (scripts/gait_plot.py)");
  cmd->add_flag("--quiet", o->quiet, "Print nothing");
  cmd->callback([o] { run_render(*o); });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 55, setup_render);
