#pragma once
// One episode of a gait, recorded for playback: the evaluator's result and step trace, and the
// joint positions at each video frame. Recording is plain simulation (no OpenGL); the frames are
// drawn afterwards from the stored poses, so a video shows exactly the evaluated episode.

#include <cstddef>
#include <string>
#include <vector>

#include "safeite/core/range.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/evaluation_result.hpp"
#include "safeite/sim/robot_model.hpp"
#include "safeite/sim/step_trace.hpp"

namespace safeite::render {

// What a recording may ask for (the flags --fps and --seconds of render, videos and the clips):
// (0, 240] frames per second, and 0.05 to 600 s, ten minutes of video.
inline Range recording_fps() { return Range::above_up_to(0, 240); }
inline Range recording_seconds() { return Range::closed(0.05, 600); }

struct RecordOptions {
  double seconds = 0.0;  // episode length (s); <= 0: the robot file's
  double fps = 30.0;     // frames per second of the video
};

struct Recording {
  std::string damage;   // "intact" or the damage's name, with " + <gap>" across a gap profile
  sim::ModelPtr model;  // the (damaged) model the episode ran on
  sim::EvaluationResult result;
  sim::StepTrace trace;
  double fps = 30.0;
  double seconds = 0.0;                   // the episode length asked for
  std::vector<std::vector<double>> qpos;  // per frame; held at the last pose after an early end
  std::vector<std::size_t> frame_step;    // per frame: the trace step it shows
  std::size_t live_frames = 0;            // frames before the episode stopped (all when valid)

  std::size_t frames() const { return qpos.size(); }
  // Time into the measured episode shown by `frame` (s).
  double time(std::size_t frame) const;
  // Whether the episode had already stopped (invalid) at `frame`.
  bool ended(std::size_t frame) const;
};

// Runs `params` once, without noise, on `robot` with `damage` (names validated: ConfigError).
// Throws InvalidArgument for a bad solution or options (fps outside recording_fps(), seconds > 0
// outside recording_seconds()).
Recording record_gait(const sim::RobotModel& robot, const sim::Damage& damage,
                      const std::vector<double>& params, const RecordOptions& options);

}  // namespace safeite::render
