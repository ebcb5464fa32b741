// Applying a resolved gap profile to a copy of the compiled mjModel (gap.hpp; docs/reality-gap.md
// says what each key changes). Like damages, the compiled arrays are edited: MuJoCo 2.2.2 has no
// model-editing API, and the intact MJCF stays the single source of truth.
#include <cmath>

#include "gap_terrain.hpp"
#include "safeite/core/error.hpp"
#include "safeite/sim/gap.hpp"

namespace safeite::sim {

namespace {

// The ground's solref/solimp are made the contact's: MuJoCo mixes two geoms' parameters by their
// solmix weights (mix = solmix1 / (solmix1 + solmix2)), so a large weight on the ground leaves the
// robot's geoms a share of 1e-6. Friction is not mixed (it is the larger of the two), so it is unchanged.
constexpr double kGroundSolmix = 1e6;

int id_of(const mjModel& m, int type, const std::string& name, const GapScale& s, const char* what) {
  const int id = mj_name2id(&m, type, name.c_str());
  if (id < 0) throw ConfigError(s.where + ": unknown " + what + " '" + name + "' in the robot model");
  return id;
}

// The elements a scale applies to: its named ones, or every one that `all` admits.
template <class Admit>
std::vector<int> targets(const mjModel& m, int type, int count, const GapScale& s, const char* what,
                         Admit all) {
  std::vector<int> ids;
  if (!s.names.empty()) {
    for (const auto& n : s.names) ids.push_back(id_of(m, type, n, s, what));
    return ids;
  }
  for (int i = 0; i < count; ++i) {
    if (all(i)) ids.push_back(i);
  }
  return ids;
}

std::vector<int> bodies(const mjModel& m, const GapScale& s) {
  return targets(m, mjOBJ_BODY, m.nbody, s, "body", [](int b) { return b > 0; });  // not the world
}
std::vector<int> joints(const mjModel& m, const GapScale& s) {
  // the floating root's free joint is the robot's pose, not one of its joints
  return targets(m, mjOBJ_JOINT, m.njnt, s, "joint", [&](int j) { return m.jnt_type[j] != mjJNT_FREE; });
}
std::vector<int> actuators(const mjModel& m, const GapScale& s) {
  return targets(m, mjOBJ_ACTUATOR, m.nu, s, "actuator", [](int) { return true; });
}
std::vector<int> limited_actuators(const mjModel& m, const GapScale& s) {
  std::vector<int> ids =
      targets(m, mjOBJ_ACTUATOR, m.nu, s, "actuator", [&](int a) { return m.actuator_forcelimited[a] != 0; });
  for (int a : ids) {
    if (!m.actuator_forcelimited[a])
      throw ConfigError(s.where + ": actuator '" + mj_id2name(&m, mjOBJ_ACTUATOR, a) +
                        "' has no forcerange to scale");
  }
  if (ids.empty()) throw ConfigError(s.where + ": the robot has no actuator with a forcerange to scale");
  return ids;
}

// Scales the dofs of each joint (a ball joint has 3).
void scale_dofs(mjModel& m, mjtNum* field, const GapScale& s) {
  const double f = s.factor.value();
  for (int j : joints(m, s)) {
    const int n = m.jnt_type[j] == mjJNT_FREE ? 6 : m.jnt_type[j] == mjJNT_BALL ? 3 : 1;
    for (int k = 0; k < n; ++k) field[m.jnt_dofadr[j] + k] *= f;
  }
}

void apply_scales(mjModel& m, const GapProfile::Perturbations& p) {
  if (p.mass) {
    // one factor for mass and inertia: the body's density changes, its shape does not
    for (int b : bodies(m, *p.mass)) {
      m.body_mass[b] *= p.mass->factor.value();
      for (int k = 0; k < 3; ++k) m.body_inertia[3 * b + k] *= p.mass->factor.value();
    }
  }
  if (p.friction) {
    for (int g : targets(m, mjOBJ_GEOM, m.ngeom, *p.friction, "geom", [](int) { return true; }))
      m.geom_friction[3 * g] *= p.friction->factor.value();  // sliding; torsional and rolling as they are
  }
  if (p.joint_damping) scale_dofs(m, m.dof_damping, *p.joint_damping);
  if (p.joint_armature) scale_dofs(m, m.dof_armature, *p.joint_armature);
  if (p.actuator_gain) {
    // a position servo's force is kp (ctrl - q): gainprm[0] = kp, biasprm[1] = -kp; the target keeps
    // its meaning and the velocity gain (biasprm[2]) is left as it is
    for (int a : actuators(m, *p.actuator_gain)) {
      m.actuator_gainprm[mjNGAIN * a] *= p.actuator_gain->factor.value();
      m.actuator_biasprm[mjNBIAS * a + 1] *= p.actuator_gain->factor.value();
    }
  }
  if (p.torque_limit) {
    for (int a : limited_actuators(m, *p.torque_limit)) {
      m.actuator_forcerange[2 * a] *= p.torque_limit->factor.value();
      m.actuator_forcerange[2 * a + 1] *= p.torque_limit->factor.value();
    }
  }
}

void apply_ground(mjModel& m, const RobotModel& robot, const GapProfile::Ground& ground) {
  for (int g = 0; g < m.ngeom; ++g) {
    if (!robot.geom_is_ground()[static_cast<std::size_t>(g)]) continue;
    if (ground.solref)
      for (int k = 0; k < mjNREF; ++k) m.geom_solref[mjNREF * g + k] = (*ground.solref)[k].value();
    if (ground.solimp)
      for (int k = 0; k < mjNIMP; ++k) m.geom_solimp[mjNIMP * g + k] = (*ground.solimp)[k].value();
    m.geom_solmix[g] = kGroundSolmix;
  }
}

// A slope as tilted gravity: walking on a plane inclined by `slope` towards `direction` is walking on
// the level floor with gravity tilted back by `slope`. The floor, the contacts and the speed measured
// along it stay as they are; only the weight's direction changes (its norm, the body weight, does not).
void apply_slope(mjModel& m, const GapProfile::Terrain& t) {
  const double g = std::sqrt(m.opt.gravity[0] * m.opt.gravity[0] + m.opt.gravity[1] * m.opt.gravity[1] +
                             m.opt.gravity[2] * m.opt.gravity[2]);
  const double slope = t.slope.value() * M_PI / 180.0;
  const double dir = t.direction.value() * M_PI / 180.0;
  m.opt.gravity[0] = -g * std::sin(slope) * std::cos(dir);
  m.opt.gravity[1] = -g * std::sin(slope) * std::sin(dir);
  m.opt.gravity[2] = -g * std::cos(slope);
}

}  // namespace

void GapProfile::check_names(const RobotModel& robot) const {
  if (empty()) return;
  // applying to a scratch copy checks every name against the compiled model, with the same messages
  const GapProfile drawn = draw(Rng(0));
  std::shared_ptr<mjModel> scratch = drawn.base_model(robot);
  drawn.apply(*scratch, robot);
}

std::shared_ptr<mjModel> GapProfile::base_model(const RobotModel& robot) const {
  if (p_.terrain && p_.terrain->steps)
    return detail::compile_with_steps(robot, *p_.terrain->steps, p_.terrain->where);
  return copy_model(*robot.model());
}

void GapProfile::apply(mjModel& m, const RobotModel& robot) const {
  if (!resolved()) {
    throw InvalidArgument("gap profile '" + name_ +
                          "' still has draws in it: apply the resolved profile (draw())");
  }
  apply_scales(m, p_);
  if (p_.ground) apply_ground(m, robot, *p_.ground);
  if (p_.terrain) apply_slope(m, *p_.terrain);
  if (p_.terrain && p_.terrain->steps) detail::fill_steps(m, *p_.terrain->steps);
  // derived constants (subtree masses, dof_M0, invweights, ...) follow the new masses and armatures
  if (p_.mass || p_.joint_armature) {
    DataPtr d = make_data(m);
    mj_setConst(&m, d.get());
  }
}

}  // namespace safeite::sim
