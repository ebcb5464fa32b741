#pragma once
// `safe-ite render` and `videos` below their flags: one gait recorded and rendered to a video or
// still (optionally beside the intact robot), and a short clip with its force plot.

#include <optional>
#include <string>
#include <vector>

#include "safeite/render/gait_video.hpp"
#include "safeite/render/recording.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::render {

struct GaitVideoRequest {
  RecordOptions record;                   // episode length and frames per second
  int width = 640, height = 480;          // per view
  bool compare = false;                   // the intact robot beside the damaged one, same controller
  bool strip = false;                     // the force and footfall plot under each view
  std::string label;                      // where the gait comes from (footer)
  std::optional<double> threshold;        // BW
  const ScriptRunner* scripts = nullptr;  // draws the force plots: needed with `strip` and by clips
};

struct GaitVideo {
  std::vector<Recording> recordings;  // [intact,] damaged
  VideoStats stats;
};

// InvalidArgument if `compare` is asked without a damage.
GaitVideo render_gait_video(const sim::RobotModel& robot, const sim::Damage& damage,
                            const std::vector<double>& params, const GaitVideoRequest& request,
                            const std::string& out);

// Per recording its speed and safety (and why it is invalid), then the file written.
std::string gait_video_text(const GaitVideo& video, const std::string& out);

// One recording written as `video` and its force plot (640x360) as `plot`; returns the recording.
// InvalidArgument if `request.scripts` is null.
Recording write_gait_clip(const sim::RobotModel& robot, const sim::Damage& damage,
                          const std::vector<double>& params, const GaitVideoRequest& request,
                          const std::string& video, const std::string& plot);

}  // namespace safeite::render
