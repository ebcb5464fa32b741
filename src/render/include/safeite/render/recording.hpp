#pragma once
// One episode of a gait, recorded for playback: the evaluator's result and step trace, and the
// joint positions at each video frame. Recording is plain simulation (no OpenGL); the frames are
// drawn afterwards from the stored poses, so a video shows exactly the evaluated episode.

#include <cstddef>
#include <string>
#include <vector>

#include "safeite/sim/damage.hpp"
#include "safeite/sim/evaluation_result.hpp"
#include "safeite/sim/robot.hpp"
#include "safeite/sim/step_trace.hpp"

namespace safeite::render {

struct RecordOptions {
  double seconds = 0.0;  // episode length (s); <= 0: the robot file's
  double fps = 30.0;     // frames per second of the video
};

struct Recording {
  std::string damage;   // "intact" or the damage's name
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
// Throws InvalidArgument for a bad solution or options (fps not in (0, 240], seconds not in
// [0.05, 600]).
Recording record_gait(const sim::Robot& robot, const sim::Damage& damage, const std::vector<double>& params,
                      const RecordOptions& options);

}  // namespace safeite::render
