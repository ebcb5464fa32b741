#include "safeite/sim/evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/core/stats.hpp"
#include "safeite/sim/controller.hpp"

namespace safeite::sim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string at_time(const char* what, double t) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%s at t=%.3f s", what, t);
  return buf;
}

}  // namespace

Evaluator::Evaluator(const Robot& robot, ModelPtr model)
    : robot_(&robot),
      model_(model ? std::move(model) : robot.model()),
      duration_(robot.config().episode.duration) {
  if (model_->nq != robot.model()->nq || model_->ngeom != robot.model()->ngeom ||
      model_->nu != robot.model()->nu) {
    throw InvalidArgument("Evaluator: the model given is not a copy of robot '" + robot.name() + "'");
  }
  data_ = make_data(*model_);
}

void Evaluator::set_duration(double seconds) {
  if (!std::isfinite(seconds)) throw InvalidArgument("Evaluator::set_duration: expected a finite duration");
  duration_ = seconds > 0 ? seconds : robot_->config().episode.duration;
}

void Evaluator::begin_trace() {
  const RobotConfig& cfg = robot_->config();
  trace_->clear();
  trace_->dt = model_->opt.timestep;
  trace_->body_weight = robot_->body_weight();
  trace_->safety_percentile = cfg.episode.safety_percentile;
  trace_->groups.clear();
  for (const ContactGroup& g : cfg.contact_groups) trace_->groups.push_back(g.name);
}

const mjModel& Evaluator::prepare_model(const NoiseConfig& noise, Rng& rng) {
  if (noise.friction_range <= 0) return *model_;
  if (!noisy_model_) noisy_model_ = copy_model(*model_);
  const double factor = rng.uniform(1.0 - noise.friction_range, 1.0 + noise.friction_range);
  for (int i = 0; i < 3 * model_->ngeom; ++i)
    noisy_model_->geom_friction[i] = model_->geom_friction[i] * factor;
  return *noisy_model_;
}

EvaluationResult Evaluator::evaluate(const std::vector<double>& params, const NoiseConfig& noise,
                                     std::uint64_t seed) {
  const Clock::time_point t_start = Clock::now();
  const RobotConfig& cfg = robot_->config();
  const PeriodicController controller(cfg, params);
  noise.validate();
  Rng rng(seed);
  const mjModel& m = prepare_model(noise, rng);
  mjData* d = data_.get();

  // initial state
  if (robot_->keyframe_id() >= 0) {
    mj_resetDataKeyframe(&m, d, robot_->keyframe_id());
  } else {
    mj_resetData(&m, d);
  }
  if (noise.initial_joint_std > 0) {
    for (const ControlledJoint& j : cfg.joints) {
      double q = d->qpos[j.qpos_adr] + rng.normal(0.0, noise.initial_joint_std);
      if (m.jnt_limited[j.joint_id])
        q = std::clamp(q, m.jnt_range[2 * j.joint_id], m.jnt_range[2 * j.joint_id + 1]);
      d->qpos[j.qpos_adr] = q;
    }
  }
  const int root_q = m.jnt_qposadr[m.body_jntadr[robot_->speed_body_id()]];
  if (noise.initial_yaw_std > 0) {
    const double yaw = rng.normal(0.0, noise.initial_yaw_std);
    const mjtNum qz[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
    mjtNum q[4];
    mju_mulQuat(q, qz, d->qpos + root_q + 3);
    mju_copy4(d->qpos + root_q + 3, q);
  }
  for (const ControlledJoint& j : cfg.joints) d->ctrl[j.actuator_id] = j.posture;
  mj_forward(&m, d);

  EvaluationResult r;
  const std::size_t n_groups = cfg.contact_groups.size();
  r.contacts.assign(n_groups, 0.0);
  std::vector<std::int64_t> touch_steps(n_groups, 0);
  std::vector<char> touching(n_groups, 0);
  const auto& geom_group = robot_->geom_group();
  const auto& is_ground = robot_->geom_is_ground();
  const ValidityConfig& v = cfg.validity;
  const int vbody = robot_->validity_body_id();
  const int sbody = robot_->speed_body_id();
  const int root_v = m.jnt_dofadr[m.body_jntadr[sbody]];
  const double dt = m.opt.timestep;
  const auto n_settle = static_cast<std::int64_t>(std::llround(cfg.episode.settle / dt));
  const auto n_steps = static_cast<std::int64_t>(std::llround(duration_ / dt));
  force_.clear();
  force_.reserve(static_cast<std::size_t>(n_steps));
  if (trace_ != nullptr) begin_trace();
  double torque_sum = 0.0;
  double physics = 0.0;
  double heading[2] = {1, 0};
  double start[2] = {0, 0};
  std::string failure;

  // One physics step and the validity checks; returns false (and sets failure) when invalid.
  auto step = [&](double t_episode) {
    const Clock::time_point t0 = Clock::now();
    mj_step(&m, d);
    physics += seconds_since(t0);
    ++r.steps;
    if (d->warning[mjWARN_BADQACC].number > 0) {
      failure = at_time("diverged (MuJoCo bad acceleration warning)", t_episode);
      return false;
    }
    for (int i = 0; i < 7; ++i) {
      if (!std::isfinite(d->qpos[root_q + i])) {
        failure = at_time("diverged (NaN/Inf state)", t_episode);
        return false;
      }
    }
    const mjtNum* lin = d->qvel + root_v;
    if (!std::isfinite(lin[0] + lin[1] + lin[2]) ||
        lin[0] * lin[0] + lin[1] * lin[1] + lin[2] * lin[2] > v.max_speed * v.max_speed) {
      failure = at_time("explosion (root speed above validity.max_speed)", t_episode);
      return false;
    }
    for (int i = root_v + 6; i < m.nv; ++i) {
      if (!(std::fabs(d->qvel[i]) <= v.max_joint_speed)) {
        failure = at_time("explosion (joint speed above validity.max_joint_speed)", t_episode);
        return false;
      }
    }
    const mjtNum* R = d->xmat + 9 * vbody;
    const double height = d->xpos[3 * vbody + 2];
    const double down_z = R[6] * v.down_axis[0] + R[7] * v.down_axis[1] + R[8] * v.down_axis[2];
    if (-down_z < v.min_down_cos) {
      failure = at_time("flipped", t_episode);
      return false;
    }
    if (height < v.min_height) {
      failure = at_time("collapsed (body below validity.min_height)", t_episode);
      return false;
    }
    if (height > v.max_height) {
      failure = at_time("explosion (body above validity.max_height)", t_episode);
      return false;
    }
    return true;
  };

  bool ok = true;
  for (std::int64_t k = 0; k < n_settle && ok; ++k) ok = step(0.0);

  if (ok) {
    const mjtNum* R = d->xmat + 9 * sbody;
    const auto& a = cfg.forward_axis;
    const double hx = R[0] * a[0] + R[1] * a[1] + R[2] * a[2];
    const double hy = R[3] * a[0] + R[4] * a[1] + R[5] * a[2];
    const double hn = std::hypot(hx, hy);
    if (hn < 1e-6) {
      ok = false;
      failure = "no heading: forward_axis is vertical after settling";
    } else {
      heading[0] = hx / hn;
      heading[1] = hy / hn;
    }
    start[0] = d->xpos[3 * sbody];
    start[1] = d->xpos[3 * sbody + 1];
  }
  if (trace_ != nullptr) {
    trace_->heading = {heading[0], heading[1]};
    trace_->start = {start[0], start[1]};
  }

  std::int64_t measured = 0;
  for (std::int64_t k = 0; k < n_steps && ok; ++k) {
    const double t = static_cast<double>(k) * dt;
    controller.targets(t, d->ctrl);
    ok = step(t);
    if (!ok) break;
    ++measured;
    double fsum = 0.0;
    std::fill(touching.begin(), touching.end(), 0);
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      int other;
      if (is_ground[con.geom1]) {
        other = con.geom2;
      } else if (is_ground[con.geom2]) {
        other = con.geom1;
      } else {
        continue;
      }
      mjtNum f[6];
      mj_contactForce(&m, d, c, f);
      fsum += f[0];
      if (geom_group[other] >= 0) touching[geom_group[other]] = 1;
    }
    force_.push_back(fsum);
    for (std::size_t g = 0; g < n_groups; ++g) touch_steps[g] += touching[g];
    for (const ControlledJoint& j : cfg.joints) torque_sum += std::fabs(d->actuator_force[j.actuator_id]);
    if (trace_ != nullptr) {
      trace_->force.push_back(fsum);
      trace_->touching.insert(trace_->touching.end(), touching.begin(), touching.end());
      trace_->position.push_back(d->xpos[3 * sbody]);
      trace_->position.push_back(d->xpos[3 * sbody + 1]);
    }
    if (observer_) observer_(m, *d);
  }

  for (std::size_t g = 0; g < n_groups; ++g) {
    r.contacts[g] = measured > 0 ? static_cast<double>(touch_steps[g]) / static_cast<double>(measured) : 0.0;
  }
  r.sim_time = static_cast<double>(r.steps) * dt;
  r.valid = ok;
  if (ok) {
    const double duration = static_cast<double>(n_steps) * dt;
    const double dx = d->xpos[3 * sbody] - start[0];
    const double dy = d->xpos[3 * sbody + 1] - start[1];
    r.speed = (dx * heading[0] + dy * heading[1]) / duration;
    r.lateral_speed = (-dx * heading[1] + dy * heading[0]) / duration;
    const double bw = robot_->body_weight();
    double sum = 0.0, peak = 0.0;
    bool finite = true;
    for (double f : force_) {
      sum += f;
      peak = std::max(peak, f);
      finite = finite && std::isfinite(f);
    }
    r.mean_force = force_.empty() ? 0.0 : sum / static_cast<double>(force_.size()) / bw;
    r.peak_force = peak / bw;
    // The safety measure: a nearest-rank percentile, i.e. the force of one control step. A non-finite
    // force makes the episode invalid below ("diverged").
    r.safety = force_.empty() || !finite
                   ? EvaluationResult::kNaN
                   : stats::quantile_nearest_rank(force_, cfg.episode.safety_percentile) / bw;
    r.mean_torque =
        measured > 0
            ? torque_sum / static_cast<double>(measured * static_cast<std::int64_t>(cfg.joints.size()))
            : 0.0;
    if (noise.speed_std > 0) r.speed *= rng.normal(1.0, noise.speed_std);
    if (noise.safety_std > 0) r.safety *= rng.normal(1.0, noise.safety_std);
    if (!std::isfinite(r.speed) || !std::isfinite(r.safety)) {
      r.valid = false;
      r.reason = "diverged (non-finite measure)";
    }
  } else {
    r.reason = failure;
  }
  if (!r.valid) {
    r.speed = r.safety = r.peak_force = r.mean_force = r.mean_torque = r.lateral_speed =
        EvaluationResult::kNaN;
  }
  r.physics_time = physics;
  r.wall_time = seconds_since(t_start);
  return r;
}

}  // namespace safeite::sim
