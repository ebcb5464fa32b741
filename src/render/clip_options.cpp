#include "safeite/render/clip_options.hpp"

#include <filesystem>

#include "safeite/core/error.hpp"
#include "safeite/render/frame_writer.hpp"

namespace safeite::render {

GaitVideoRequest clip_request(const ClipOptions& options, double episode_s) {
  GaitVideoRequest r;
  parse_size(options.size, options.size_flag, r.width, r.height);
  r.record = {options.seconds > 0 ? options.seconds : episode_s, options.fps};
  return r;
}

void check_clip_output(const std::string& video, const ClipOptions& options) {
  int w = 0, h = 0;
  parse_size(options.size, options.size_flag, w, h);
  const std::string ext = std::filesystem::path(video).extension().string();
  if (ext != ".gif" && ext != ".mp4" && ext != ".png")
    throw InvalidArgument("--video '" + video + "': expected a file name ending in .gif, .mp4 or .png");
  const OutputKind kind = output_kind(video);
  if (kind == OutputKind::kMp4 && (w % 2 != 0 || h % 2 != 0))
    throw InvalidArgument(options.size_flag + " " + options.size + ": an MP4 needs an even width and height");
  if (kind != OutputKind::kPng) find_ffmpeg();
  check_writable(video);
  check_writable(clip_plot_path(video));
}

std::string clip_plot_path(const std::string& video) {
  const std::filesystem::path p(video);
  return (p.parent_path() / (p.stem().string() + "_force.png")).string();
}

}  // namespace safeite::render
