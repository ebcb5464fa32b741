#pragma once
// The short clip with its force plot that `videos`, `adapt --video` and `report --videos` write: its
// options, the checks made before any long work, and where its force plot goes. The clip itself is
// drawn by write_gait_clip (gait_clip.hpp).

#include <string>

#include "safeite/render/gait_clip.hpp"

namespace safeite::render {

struct ClipOptions {
  std::string size = "320x240";  // WIDTHxHEIGHT per clip
  double fps = 10.0;
  double seconds = 0.0;              // 0: the gait's episode (the map's or log's)
  std::string size_flag = "--size";  // named in a bad size's message
};

// The request of write_gait_clip for `options`: its size (InvalidArgument naming size_flag when
// malformed), fps and length (`episode_s` when options.seconds is 0; 0 there: the robot file's).
GaitVideoRequest clip_request(const ClipOptions& options, double episode_s);

// Refuses what would make the clip fail at its end: an extension other than .gif, .mp4 or .png, a
// bad size or an odd one for an MP4 (InvalidArgument), ffmpeg missing for a video (RenderError),
// and an unwritable clip or force-plot file (IoError).
void check_clip_output(const std::string& video, const ClipOptions& options);

// The force plot's file beside a clip: "out/best.gif" -> "out/best_force.png".
std::string clip_plot_path(const std::string& video);

}  // namespace safeite::render
