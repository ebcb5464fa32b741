#include "safeite/render/recording.hpp"

#include <algorithm>
#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/sim/evaluator.hpp"

namespace safeite::render {

double Recording::time(std::size_t frame) const {
  return static_cast<double>(frame_step.at(frame) + 1) * trace.dt;
}

bool Recording::ended(std::size_t frame) const { return frame >= live_frames; }

Recording record_gait(const sim::RobotModel& robot, const sim::Damage& damage,
                      const std::vector<double>& params, const RecordOptions& options) {
  check_range("fps", options.fps, recording_fps());
  if (!(options.seconds <= 0)) check_range("seconds", options.seconds, recording_seconds());
  Recording rec;
  // the title names the gap too: "locked_hip + gap-hard"
  rec.damage = damage.gap().empty() ? damage.name() : damage.name() + " + " + damage.gap().name();
  rec.model = damage.apply(robot);
  rec.fps = options.fps;
  rec.seconds = options.seconds > 0 ? options.seconds : robot.config().episode.duration;

  sim::Evaluator evaluator(robot, rec.model);
  evaluator.set_control_latency(damage.gap().latency_steps());
  evaluator.set_duration(rec.seconds);
  evaluator.set_trace(&rec.trace);
  const double dt = rec.model->opt.timestep;
  // Frames at t = 0, 1/fps, ..., seconds: the last one shows the end of the episode.
  const auto n_frames = static_cast<std::size_t>(std::llround(rec.seconds * rec.fps)) + 1;
  // Frame i shows the state after step max(0, round(i / (fps dt)) - 1), i.e. at time ~ i / fps.
  auto step_of = [&](std::size_t i) {
    const auto k = static_cast<long long>(std::llround(static_cast<double>(i) / (rec.fps * dt))) - 1;
    return static_cast<std::size_t>(std::max(0LL, k));
  };
  std::size_t step = 0;
  evaluator.set_step_observer([&](const mjModel& m, const mjData& d) {
    while (rec.qpos.size() < n_frames && step_of(rec.qpos.size()) == step) {
      rec.qpos.emplace_back(d.qpos, d.qpos + m.nq);
      rec.frame_step.push_back(step);
    }
    ++step;
  });
  rec.result = evaluator.evaluate(params);
  rec.live_frames = rec.qpos.size();
  if (rec.qpos.empty()) {  // stopped while settling: show the initial pose
    sim::DataPtr data = sim::make_data(*rec.model);
    if (robot.keyframe_id() >= 0) mj_resetDataKeyframe(rec.model.get(), data.get(), robot.keyframe_id());
    rec.qpos.emplace_back(data->qpos, data->qpos + rec.model->nq);
    rec.frame_step.push_back(0);
  }
  while (rec.qpos.size() < n_frames) {
    rec.qpos.push_back(rec.qpos.back());
    rec.frame_step.push_back(rec.frame_step.back());
  }
  return rec;
}

}  // namespace safeite::render
