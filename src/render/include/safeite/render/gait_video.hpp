#pragma once
// A video (MP4, GIF) or still (PNG, the last frame) of recorded gaits: one view per recording, side
// by side, each with its torso-tracking camera and overlay, and optionally the force and footfall
// plot of each gait as a strip under it, with a cursor at the current time. Frames are
// deterministic: software rendering of a fixed viewport, and a bit-exact encoder.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "safeite/core/script_runner.hpp"
#include "safeite/render/recording.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::render {

struct VideoRequest {
  std::vector<const Recording*> views;  // 1 or 2 (side by side), all of the same robot and length
  std::vector<std::string> titles;      // per view (default: the damage's name)
  std::string footer;                   // bottom left of the first view: where the gait comes from
  std::optional<double> threshold;      // BW, the map's safety threshold
  int width = 640;                      // pixels per view
  int height = 480;
  bool strip = false;                     // add the force/footfall plot under each view
  const ScriptRunner* scripts = nullptr;  // draws the strips (gait_plot.hpp); needed with `strip`
};

struct VideoStats {
  std::size_t frames = 0;
  int width = 0, height = 0;  // of the whole picture
  double render_seconds = 0;  // wall time of drawing and encoding
};

// Renders `request` into `out` (.mp4, .gif or .png by its extension). Checks the output (extension,
// writable, ffmpeg present for videos) before rendering; RenderError if no OpenGL context can be
// made (naming the packages), InvalidArgument for bad sizes.
VideoStats write_video(const sim::RobotModel& robot, const VideoRequest& request, const std::string& out);

// Parses "WxH" (16..4096 each); InvalidArgument naming `what` otherwise.
void parse_size(const std::string& text, const std::string& what, int& width, int& height);

}  // namespace safeite::render
