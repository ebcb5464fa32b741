#include "clip.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "safeite/core/log.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/pipeline/experiment_videos.hpp"
#include "safeite/render/frame_writer.hpp"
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
  render::GaitVideoRequest r;
  render::parse_size(options.size, options.size_flag, r.width, r.height);
  r.record = {options.seconds > 0 ? options.seconds : gait.seconds, options.fps};
  r.label = gait.label;
  r.threshold = gait.threshold;
  const render::Recording rec = render::write_gait_clip(
      gait.robot, sim::Damage::named(gait.robot, gait.damage), gait.params, r, video, plot);
  return nlohmann::json{{"speed", rec.result.speed}, {"safety", rec.result.safety}};
}

void check_clip_output(const std::string& video, const ClipOptions& options) {
  int w = 0, h = 0;
  render::parse_size(options.size, options.size_flag, w, h);
  const std::string ext = std::filesystem::path(video).extension().string();
  if (ext != ".gif" && ext != ".mp4" && ext != ".png")
    throw InvalidArgument("--video '" + video + "': expected a file name ending in .gif, .mp4 or .png");
  const render::OutputKind kind = render::output_kind(video);
  if (kind == render::OutputKind::kMp4 && (w % 2 != 0 || h % 2 != 0))
    throw InvalidArgument(options.size_flag + " " + options.size + ": an MP4 needs an even width and height");
  if (kind != render::OutputKind::kPng) render::find_ffmpeg();
  render::check_writable(video);
  render::check_writable(clip_plot_path(video));
}

std::string clip_plot_path(const std::string& video) {
  std::filesystem::path p(video);
  return (p.parent_path() / (p.stem().string() + "_force.png")).string();
}

void write_experiment_clips(const std::string& dir, const std::string& format, const ClipOptions& options) {
  pipeline::check_video_format(format);
  const auto writer = [&](const pipeline::Gait& gait, const std::string& video, const std::string& plot) {
    return write_clip(gait, options, video, plot);
  };
  pipeline::write_experiment_videos(dir, format, writer, std::cout);
}

// The log's best safe trial as a clip; a run without a safe trial has none to show (a warning).
void write_best_safe_clip(const std::string& log, const std::string& video, const ClipOptions& clip,
                          bool json) {
  const std::vector<ite::TrialRecord> trials = ite::read_trial_log(log).trials;
  if (std::none_of(trials.begin(), trials.end(), [](const ite::TrialRecord& t) { return t.ok && t.safe; })) {
    log::warn("--video: no video written: {} has no safe trial", log);
    return;
  }
  pipeline::GaitSourceOptions source;
  source.log = log;
  source.best_safe = true;
  write_clip(pipeline::resolve_gait(source), clip, video, clip_plot_path(video));
  if (json) {
    log::info("--video: wrote {} and {}", video, clip_plot_path(video));
  } else {
    std::printf("video: %s (force plot %s)\n", video.c_str(), clip_plot_path(video).c_str());
  }
}

}  // namespace safeite::app
