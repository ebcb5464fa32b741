#include "safeite/sim/damage.hpp"

#include <algorithm>
#include <cmath>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace safeite::sim {

namespace {

// Joint stiffness that pulls a locked joint back to its angle (N m/rad), on top of the clamped range.
// MuJoCo applies joint stiffness explicitly, so it is capped at M0 / dt^2 (M0 the joint's diagonal
// inertia at qpos0, armature included), which keeps omega dt <= 1: a light leg joint (the hexapod's)
// would otherwise diverge. The crawler's locked joints are heavy enough to keep the full value.
constexpr double kLockStiffness = 2000.0;
constexpr double kLockHalfWidth = 0.005;  // rad, the locked joint's remaining range

int require(const mjModel& m, int type, const Damage::Change& c, const char* what) {
  const int id = mj_name2id(&m, type, c.target.c_str());
  if (id < 0) throw ConfigError(c.where + ": unknown " + what + " '" + c.target + "' in the robot model");
  return id;
}

void disable_actuator(mjModel& m, int a) {
  m.actuator_gainprm[mjNGAIN * a] = 0;
  m.actuator_biasprm[mjNBIAS * a + 1] = 0;
  m.actuator_biasprm[mjNBIAS * a + 2] = 0;
}

void disable_joint_actuators(mjModel& m, int joint) {
  for (int a = 0; a < m.nu; ++a) {
    if (m.actuator_trntype[a] == mjTRN_JOINT && m.actuator_trnid[2 * a] == joint) disable_actuator(m, a);
  }
}

bool in_subtree(const mjModel& m, int body, int root) {
  for (int b = body; b > 0; b = m.body_parentid[b]) {
    if (b == root) return true;
  }
  return root == 0;
}

void lock_joint(mjModel& m, int j, double angle, const Damage::Change& c) {
  if (m.jnt_type[j] != mjJNT_HINGE && m.jnt_type[j] != mjJNT_SLIDE) {
    throw ConfigError(c.where + ": joint '" + c.target + "' must be a hinge or slide joint to be locked");
  }
  if (m.jnt_limited[j] && (angle < m.jnt_range[2 * j] || angle > m.jnt_range[2 * j + 1])) {
    throw ConfigError(c.where + ": angle " + std::to_string(angle) + " is outside joint '" + c.target +
                      "' range [" + std::to_string(m.jnt_range[2 * j]) + ", " +
                      std::to_string(m.jnt_range[2 * j + 1]) + "]");
  }
  const int q = m.jnt_qposadr[j];
  m.jnt_limited[j] = 1;
  m.jnt_range[2 * j] = angle - kLockHalfWidth;
  m.jnt_range[2 * j + 1] = angle + kLockHalfWidth;
  const double dt = m.opt.timestep;
  m.jnt_stiffness[j] = std::min(kLockStiffness, m.dof_M0[m.jnt_dofadr[j]] / (dt * dt));
  // a stiffer, harder joint limit than MuJoCo's default (time constant 2 dt is the stable minimum)
  m.jnt_solref[mjNREF * j] = std::max(2.0 * m.opt.timestep, 0.01);
  m.jnt_solref[mjNREF * j + 1] = 1.0;
  m.jnt_solimp[mjNIMP * j] = 0.95;
  m.jnt_solimp[mjNIMP * j + 1] = 0.99;
  m.qpos_spring[q] = angle;
  // start every episode at the locked angle
  m.qpos0[q] = angle;
  for (int k = 0; k < m.nkey; ++k) m.key_qpos[k * m.nq + q] = angle;
  disable_joint_actuators(m, j);
}

void remove_segment(mjModel& m, int body) {
  for (int b = 1; b < m.nbody; ++b) {
    if (!in_subtree(m, b, body)) continue;
    m.body_mass[b] = 1e-3;
    for (int k = 0; k < 3; ++k) m.body_inertia[3 * b + k] = 1e-6;
    for (int j = m.body_jntadr[b]; j >= 0 && j < m.body_jntadr[b] + m.body_jntnum[b]; ++j) {
      disable_joint_actuators(m, j);
    }
  }
  for (int g = 0; g < m.ngeom; ++g) {
    if (!in_subtree(m, m.geom_bodyid[g], body)) continue;
    m.geom_contype[g] = 0;
    m.geom_conaffinity[g] = 0;
    m.geom_rgba[4 * g + 3] = 0.15f;
  }
}

void shorten_segment(mjModel& m, int body, double factor) {
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_bodyid[g] != body) continue;
    for (int k = 0; k < 3; ++k) m.geom_pos[3 * g + k] *= factor;
    if (m.geom_type[g] == mjGEOM_CAPSULE || m.geom_type[g] == mjGEOM_CYLINDER)
      m.geom_size[3 * g + 1] *= factor;
  }
  for (int b = body + 1; b < m.nbody; ++b) {
    if (m.body_parentid[b] == body) {
      for (int k = 0; k < 3; ++k) m.body_pos[3 * b + k] *= factor;
    }
  }
  m.body_mass[body] *= factor;
  for (int k = 0; k < 3; ++k) {
    m.body_ipos[3 * body + k] *= factor;
    m.body_inertia[3 * body + k] *= factor * factor * factor;
  }
}

}  // namespace

Damage Damage::parse(const std::string& yaml_text, const std::string& origin) {
  const config::Node root = config::Node::parse(yaml_text, origin);
  root.expect_keys({"name", "description", "changes"});
  Damage d;
  d.name_ = root.get<std::string>("name");
  d.description_ = root.get<std::string>("description", "");
  const config::Node changes = root.at("changes");
  for (const auto& cn : changes.items()) {
    Change c;
    c.where = cn.origin() + ": " + cn.path();
    const std::string type = cn.get<std::string>("type");
    if (type == "lock_joint") {
      cn.expect_keys({"type", "joint", "angle"});
      c.kind = Kind::kLockJoint;
      c.target = cn.get<std::string>("joint");
      c.value = cn.get_in<double>("angle", Range::closed(-100, 100));  // rad (m for a slide joint)
    } else if (type == "passive_joint") {
      cn.expect_keys({"type", "joint"});
      c.kind = Kind::kPassiveJoint;
      c.target = cn.get<std::string>("joint");
    } else if (type == "scale_torque") {
      cn.expect_keys({"type", "actuator", "factor"});
      c.kind = Kind::kScaleTorque;
      c.target = cn.get<std::string>("actuator");
      c.value = cn.get_in<double>("factor", Range::closed(0, 100));
    } else if (type == "remove_segment") {
      cn.expect_keys({"type", "body"});
      c.kind = Kind::kRemoveSegment;
      c.target = cn.get<std::string>("body");
    } else if (type == "shorten_segment") {
      cn.expect_keys({"type", "body", "factor"});
      c.kind = Kind::kShortenSegment;
      c.target = cn.get<std::string>("body");
      c.value = cn.get_in<double>("factor", Range::above_up_to(0, 1));
    } else {
      cn.at("type").fail(
          "unknown damage type '" + type +
          "' (expected lock_joint, passive_joint, scale_torque, remove_segment or shorten_segment)");
    }
    d.changes_.push_back(c);
  }
  if (d.changes_.empty()) changes.fail("expected at least one change");
  return d;
}

Damage Damage::load_file(const std::string& path) {
  if (!io::file_exists(path)) throw ConfigError(path + ": damage file not found");
  return parse(io::read_file(path), path);
}

Damage Damage::named(const RobotModel& robot, const std::string& name_or_file) {
  if (name_or_file == "none" || name_or_file == "intact") return Damage();
  const auto& table = robot.config().damages;
  const auto it = table.find(name_or_file);
  if (it != table.end()) return load_file(it->second);
  if (io::file_exists(name_or_file)) return load_file(name_or_file);
  std::string known;
  for (const auto& n : robot.damage_names()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("unknown damage '" + name_or_file + "': not a damage of robot '" + robot.name() +
                    "' (known: intact, " + known + ") and not an existing YAML file");
}

Damage Damage::named(const RobotModel& robot, const std::string& name_or_file, const std::string& gap,
                     std::uint64_t seed) {
  const Damage damage = named(robot, name_or_file);
  if (gap.empty()) return damage;
  return damage.with_gap(GapProfile::named(robot, gap).draw_for_run(seed));
}

Damage Damage::with_gap(GapProfile gap) const {
  if (!gap.resolved()) {
    throw InvalidArgument("damage '" + name_ + "' with gap profile '" + gap.name() +
                          "': the profile still has draws in it (resolve it with draw())");
  }
  Damage d = *this;
  d.gap_ = std::move(gap);
  return d;
}

ModelPtr Damage::apply(const RobotModel& robot) const {
  if (empty()) return robot.model();
  // the robot's model, or with a gap's terrain of steps its MJCF recompiled with a heightfield ground
  std::shared_ptr<mjModel> copy = gap_.base_model(robot);
  mjModel& m = *copy;
  bool inertia_changed = false;
  for (const Change& c : changes_) {
    switch (c.kind) {
      case Kind::kLockJoint:
        lock_joint(m, require(m, mjOBJ_JOINT, c, "joint"), c.value, c);
        break;
      case Kind::kPassiveJoint:
        disable_joint_actuators(m, require(m, mjOBJ_JOINT, c, "joint"));
        break;
      case Kind::kScaleTorque: {
        const int a = require(m, mjOBJ_ACTUATOR, c, "actuator");
        if (!m.actuator_forcelimited[a]) {
          throw ConfigError(c.where + ": actuator '" + c.target + "' has no forcerange to scale");
        }
        m.actuator_forcerange[2 * a] *= c.value;
        m.actuator_forcerange[2 * a + 1] *= c.value;
        break;
      }
      case Kind::kRemoveSegment:
        remove_segment(m, require(m, mjOBJ_BODY, c, "body"));
        inertia_changed = true;
        break;
      case Kind::kShortenSegment:
        shorten_segment(m, require(m, mjOBJ_BODY, c, "body"), c.value);
        inertia_changed = true;
        break;
    }
  }
  // derived constants (subtree masses, invweights, ...) follow the new masses and lengths
  if (inertia_changed) {
    DataPtr d = make_data(m);
    mj_setConst(&m, d.get());
  }
  // the damaged robot across the gap: the gap's scales act on the damaged values
  if (!gap_.empty()) gap_.apply(m, robot);
  return copy;
}

}  // namespace safeite::sim
