#include "clip.hpp"

#include <cstdio>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "python_scripts.hpp"
#include "safeite/core/log.hpp"
#include "safeite/pipeline/experiment_videos.hpp"
#include "safeite/render/gait_clip.hpp"
#include "safeite/render/recording.hpp"
#include "safeite/sim/damage.hpp"

namespace safeite::app {

void add_clip_options(CLI::App& cmd, ClipOptions& options, const std::string& prefix) {
  options.size_flag = "--" + prefix + "size";
  cmd.add_option("--" + prefix + "size", options.size, "WIDTHxHEIGHT of each clip")->capture_default_str();
  cmd.add_option("--" + prefix + "fps", options.fps, "Frames per second")
      ->transform(in_range<double>(render::recording_fps()))
      ->capture_default_str();
  cmd.add_option("--" + prefix + "seconds", options.seconds, "Clip length in s (default: the runs' episode)")
      ->transform(in_range<double>(render::recording_seconds()));
}

nlohmann::json write_clip(const pipeline::Gait& gait, const ClipOptions& options, const std::string& video,
                          const std::string& plot) {
  render::GaitVideoRequest r = render::clip_request(options, gait.seconds);
  r.label = gait.label;
  r.threshold = gait.threshold;
  r.scripts = &python_scripts();
  const render::Recording rec =
      render::write_gait_clip(gait.robot, sim::Damage::named(gait.robot, gait.damage).with_gap(gait.gap),
                              gait.params, r, video, plot);
  return nlohmann::json{{"speed", rec.result.speed}, {"safety", rec.result.safety}};
}

void write_experiment_clips(const std::string& dir, const std::string& format, const ClipOptions& options) {
  pipeline::check_video_format(format);
  const auto writer = [&](const pipeline::Gait& gait, const std::string& video, const std::string& plot) {
    return write_clip(gait, options, video, plot);
  };
  pipeline::write_experiment_videos(dir, format, writer, std::cout);
}

void write_best_safe_clip(const std::string& log, const std::string& video, const ClipOptions& clip,
                          bool json) {
  const std::optional<pipeline::Gait> gait = pipeline::best_safe_gait(log);
  if (!gait) {
    log::warn("--video: no video written: {} has no safe trial", log);
    return;
  }
  write_clip(*gait, clip, video, clip_plot_path(video));
  if (json) {
    log::info("--video: wrote {} and {}", video, clip_plot_path(video));
  } else {
    std::printf("video: %s (force plot %s)\n", video.c_str(), clip_plot_path(video).c_str());
  }
}

}  // namespace safeite::app
