#include "safeite/sim/robot_model.hpp"

#include <cmath>
#include <cstdlib>
#include <set>

#include "safeite/core/config.hpp"
#include "safeite/core/data_dir.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/sim/controller.hpp"

namespace safeite::sim {

namespace {

std::string resolve(const std::string& base_file, const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  return io::parent_directory(base_file) + "/" + path;
}

// Lengths (m) and angles (rad) of the robot file: far beyond any robot, short of overflow.
const Range kLength = Range::closed(-1000, 1000);
// Joint amplitudes and offsets (rad, or m for a slide joint) and frequencies (Hz).
const Range kAmplitude = Range::closed(0, 100);
const Range kFrequency = Range::above_up_to(0, 100);

std::array<double, 3> unit_axis(const config::Node& node) {
  const auto v = node.as_in<std::vector<double>>(kLength);
  if (v.size() != 3) node.fail("expected 3 numbers (an axis), got " + std::to_string(v.size()));
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n < 1e-9) node.fail("expected a non-zero axis");
  return {v[0] / n, v[1] / n, v[2] / n};
}

int find_id(const mjModel& m, int type, const config::Node& node, const std::string& what) {
  const std::string name = node.as<std::string>();
  const int id = mj_name2id(&m, type, name.c_str());
  if (id < 0) node.fail("unknown " + what + " '" + name + "' in the MJCF model");
  return id;
}

// One entry of `joints`: a hinge or slide joint driven by a position servo; `seen` holds the names
// of the entries before it.
ControlledJoint parse_joint(const config::Node& jn, const mjModel& m, const mjtNum* posture,
                            std::set<std::string>& seen) {
  jn.expect_keys({"name", "actuator", "amplitude", "offset"});
  ControlledJoint j;
  j.name = jn.get<std::string>("name");
  if (!seen.insert(j.name).second) jn.at("name").fail("joint '" + j.name + "' listed twice");
  j.joint_id = find_id(m, mjOBJ_JOINT, jn.at("name"), "joint");
  if (m.jnt_type[j.joint_id] != mjJNT_HINGE && m.jnt_type[j.joint_id] != mjJNT_SLIDE) {
    jn.at("name").fail("joint '" + j.name + "' must be a hinge or slide joint");
  }
  j.actuator = jn.get<std::string>("actuator", j.name);
  const int a = mj_name2id(&m, mjOBJ_ACTUATOR, j.actuator.c_str());
  if (a < 0) jn.fail("unknown actuator '" + j.actuator + "' in the MJCF model");
  if (m.actuator_trntype[a] != mjTRN_JOINT || m.actuator_trnid[2 * a] != j.joint_id) {
    jn.fail("actuator '" + j.actuator + "' does not drive joint '" + j.name + "'");
  }
  if (m.actuator_biastype[a] != mjBIAS_AFFINE || m.actuator_biasprm[10 * a + 1] >= 0) {
    jn.fail("actuator '" + j.actuator + "' is not a position servo (<position> in MJCF)");
  }
  j.actuator_id = a;
  j.qpos_adr = m.jnt_qposadr[j.joint_id];
  j.dof_adr = m.jnt_dofadr[j.joint_id];
  j.posture = posture[j.qpos_adr];
  j.amplitude_max = jn.get_in<double>("amplitude", kAmplitude, 0.0);
  j.offset_max = jn.get_in<double>("offset", kAmplitude, 0.0);
  if (m.actuator_ctrllimited[a]) {
    j.ctrl_min = m.actuator_ctrlrange[2 * a];
    j.ctrl_max = m.actuator_ctrlrange[2 * a + 1];
  } else if (m.jnt_limited[j.joint_id]) {
    j.ctrl_min = m.jnt_range[2 * j.joint_id];
    j.ctrl_max = m.jnt_range[2 * j.joint_id + 1];
  } else {
    j.ctrl_min = -1e9;
    j.ctrl_max = 1e9;
  }
  if (j.posture < j.ctrl_min || j.posture > j.ctrl_max) {
    jn.fail("the initial posture angle " + std::to_string(j.posture) + " of joint '" + j.name +
            "' is outside its control range [" + std::to_string(j.ctrl_min) + ", " +
            std::to_string(j.ctrl_max) + "]");
  }
  return j;
}

std::vector<ControlledJoint> parse_joints(const config::Node& joints, const mjModel& m,
                                          const mjtNum* posture) {
  std::vector<ControlledJoint> out;
  std::set<std::string> seen;
  for (const auto& jn : joints.items()) out.push_back(parse_joint(jn, m, posture, seen));
  if (out.empty()) joints.fail("expected at least one actuated joint");
  return out;
}

// The contact groups (the descriptor); fills geom_group (per geom: its group or -1).
std::vector<ContactGroup> parse_contact_groups(const config::Node& groups, const mjModel& m,
                                               const std::vector<char>& geom_is_ground,
                                               std::vector<int>& geom_group) {
  geom_group.assign(m.ngeom, -1);
  if (!groups.is_map() || groups.size() == 0) groups.fail("expected a mapping limb -> list of geoms");
  std::vector<ContactGroup> out;
  for (const auto& name : groups.keys()) {
    ContactGroup g;
    g.name = name;
    for (const auto& gn : groups.at(name).items()) {
      const int id = find_id(m, mjOBJ_GEOM, gn, "geom");
      if (geom_group[id] >= 0) gn.fail("geom '" + gn.as<std::string>() + "' is in two contact groups");
      if (geom_is_ground[id]) gn.fail("a ground geom cannot be in a contact group");
      geom_group[id] = static_cast<int>(out.size());
      g.geoms.push_back(gn.as<std::string>());
      g.geom_ids.push_back(id);
    }
    if (g.geoms.empty()) groups.at(name).fail("expected at least one geom");
    out.push_back(g);
  }
  return out;
}

void parse_episode(const config::Node& e, EpisodeConfig& episode) {
  e.expect_keys({"duration", "settle", "ramp", "safety_percentile"});
  episode.duration = e.get_in<double>("duration", episode_seconds(), episode.duration);
  episode.settle = e.get_in<double>("settle", Range::closed(0, kMaxEpisodeSeconds), episode.settle);
  episode.ramp = e.get_in<double>("ramp", Range::closed(0, kMaxEpisodeSeconds), episode.ramp);
  episode.safety_percentile =
      e.get_in<double>("safety_percentile", Range::above_up_to(0, 1), episode.safety_percentile);
}

// The `validity` section over its defaults; returns the id of its body, or -1 if it names none.
int parse_validity(const config::Node& vn, const mjModel& m, ValidityConfig& v) {
  vn.expect_keys(
      {"body", "down_axis", "min_down_cos", "min_height", "max_height", "max_speed", "max_joint_speed"});
  if (vn.has("body")) v.body = vn.get<std::string>("body");
  if (vn.has("down_axis")) v.down_axis = unit_axis(vn.at("down_axis"));
  v.min_down_cos = vn.get_in<double>("min_down_cos", Range::closed(-1, 1), v.min_down_cos);
  v.min_height = vn.get_in<double>("min_height", kLength, v.min_height);
  v.max_height = vn.get_in<double>("max_height", Range::above_up_to(0, kLength.hi), v.max_height);
  if (v.max_height <= v.min_height) vn.at("max_height").fail("expected max_height > min_height");
  v.max_speed = vn.get_in<double>("max_speed", Range::above_up_to(0, 1000), v.max_speed);  // m/s
  v.max_joint_speed =
      vn.get_in<double>("max_joint_speed", Range::above_up_to(0, 1e6), v.max_joint_speed);  // rad/s
  return vn.has("body") ? find_id(m, mjOBJ_BODY, vn.at("body"), "body") : -1;
}

// One signal of the square-wave controller: {name, drive: {joint: scale, ...}}.
ControllerSignal parse_signal(const config::Node& sn, const std::vector<ControlledJoint>& joints,
                              std::vector<char>& driven) {
  sn.expect_keys({"name", "drive"});
  ControllerSignal s;
  s.name = sn.get<std::string>("name");
  const config::Node drive = sn.at("drive");
  if (!drive.is_map() || drive.size() == 0)
    drive.fail("expected a mapping joint -> scale (rad at amplitude 1)");
  for (const auto& joint : drive.keys()) {
    std::size_t j = 0;
    while (j < joints.size() && joints[j].name != joint) ++j;
    if (j == joints.size()) drive.at(joint).fail("joint '" + joint + "' is not in `joints`");
    if (driven[j]) drive.at(joint).fail("joint '" + joint + "' is driven by two signals");
    driven[j] = 1;
    s.drives.push_back({j, drive.get_in<double>(joint, Range::closed(-10, 10))});  // rad at amplitude 1
  }
  return s;
}

// The `controller` section; absent = the sine controller.
ControllerConfig parse_controller(const config::Node& cn, const std::vector<ControlledJoint>& joints) {
  ControllerConfig c;
  cn.expect_keys({"type", "frequency", "samples", "smoothing", "signals"});
  const std::string type = cn.get<std::string>("type");
  if (type == "sine") {
    for (const char* key : {"frequency", "samples", "smoothing", "signals"}) {
      if (cn.has(key))
        cn.at(key).fail("not a setting of the sine controller (its frequency range is top-level)");
    }
    return c;
  }
  if (type != "square_wave")
    cn.at("type").fail("unknown controller type '" + type + "' (expected sine or square_wave)");
  c.kind = ControllerConfig::Kind::kSquareWave;
  c.frequency = cn.get_in<double>("frequency", kFrequency, c.frequency);
  c.samples = cn.get_in<int>("samples", Range::count(10, 100000), c.samples);
  // a fraction of the period
  c.smoothing = cn.get_in<double>("smoothing", Range::from_below(0, 0.5), c.smoothing);
  std::vector<char> driven(joints.size(), 0);
  for (const auto& sn : cn.at("signals").items()) c.signals.push_back(parse_signal(sn, joints, driven));
  if (c.signals.empty()) cn.at("signals").fail("expected at least one signal");
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (!driven[j]) cn.at("signals").fail("joint '" + joints[j].name + "' is driven by no signal");
  }
  return c;
}

std::vector<double> parse_reference(const config::Node& r, const RobotConfig& c, std::size_t num_params) {
  std::vector<double> reference = r.as_in<std::vector<double>>(Range::probability());
  if (reference.size() != num_params) {
    r.fail("expected " + std::to_string(num_params) + " values (" + PeriodicController::layout(c) +
           "), got " + std::to_string(reference.size()));
  }
  return reference;
}

void parse_damages(const config::Node& d, const std::string& yaml_path, RobotConfig& c) {
  if (!d.is_map()) d.fail("expected a mapping name -> damage YAML file");
  for (const auto& name : d.keys()) {
    const std::string path = resolve(yaml_path, d.get<std::string>(name));
    if (!io::file_exists(path)) d.at(name).fail("damage file '" + path + "' not found");
    c.damages[name] = path;
    c.damage_order.push_back(name);
  }
}

// Total mass times |gravity| (N).
double body_weight_of(const mjModel& m) {
  double mass = 0;
  for (int b = 0; b < m.nbody; ++b) mass += m.body_mass[b];
  return mass * std::sqrt(m.opt.gravity[0] * m.opt.gravity[0] + m.opt.gravity[1] * m.opt.gravity[1] +
                          m.opt.gravity[2] * m.opt.gravity[2]);
}

// The compiled MJCF model with the robot file's `physics:` settings applied, before any mjData.
std::shared_ptr<mjModel> load_model(const config::Node& root, const std::string& yaml_path, RobotConfig& c) {
  c.model_file = resolve(yaml_path, root.get<std::string>("model"));
  std::shared_ptr<mjModel> model;
  try {
    model = load_mjcf(c.model_file);
  } catch (const ConfigError& e) {
    throw ConfigError(yaml_path + ": model: " + e.what());
  }
  if (root.has("physics")) c.physics = PhysicsOptions::from_config(root.at("physics"));
  c.physics.apply(*model);
  return model;
}

}  // namespace

void check_episode_steps(const std::string& name, double seconds, double timestep) {
  const double steps = seconds / timestep;
  if (!(steps <= kMaxEpisodeSteps)) {
    throw InvalidArgument(name + ": " + number_text(seconds) + " s at the model's timestep of " +
                          number_text(timestep) + " s is " + number_text(std::ceil(steps)) +
                          " physics steps, more than the " + number_text(kMaxEpisodeSteps) +
                          " an episode may have");
  }
}

std::size_t RobotModel::num_params() const { return PeriodicController::num_params(config_); }

RobotModel RobotModel::load(const std::string& yaml_path) {
  const config::Node root = config::Node::load_file(yaml_path);
  root.expect_keys({"name", "model", "keyframe", "speed_body", "forward_axis", "ground_geoms", "frequency",
                    "controller", "joints", "contact_groups", "episode", "validity", "noise", "reference",
                    "damages", "physics"});
  RobotModel robot;
  RobotConfig& c = robot.config_;
  c.file = yaml_path;
  c.name = root.get<std::string>("name");
  robot.model_ = load_model(root, yaml_path, c);
  const mjModel& m = *robot.model_;
  robot.hash_ = io::hex64(io::fnv1a64(io::read_file(c.model_file), io::fnv1a64(io::read_file(yaml_path))));

  // initial state
  c.keyframe = root.get<std::string>("keyframe", "");
  if (!c.keyframe.empty()) robot.keyframe_id_ = find_id(m, mjOBJ_KEY, root.at("keyframe"), "keyframe");
  const mjtNum* posture = robot.keyframe_id_ >= 0 ? m.key_qpos + robot.keyframe_id_ * m.nq : m.qpos0;

  c.speed_body = root.get<std::string>("speed_body");
  robot.speed_body_id_ = find_id(m, mjOBJ_BODY, root.at("speed_body"), "body");
  if (m.body_jntnum[robot.speed_body_id_] < 1 ||
      m.jnt_type[m.body_jntadr[robot.speed_body_id_]] != mjJNT_FREE) {
    root.at("speed_body").fail("expected a body with a free joint (the floating base)");
  }
  c.forward_axis = unit_axis(root.at("forward_axis"));

  robot.geom_is_ground_.assign(m.ngeom, 0);
  for (const auto& g : root.at("ground_geoms").items()) {
    c.ground_geoms.push_back(g.as<std::string>());
    robot.geom_is_ground_[find_id(m, mjOBJ_GEOM, g, "geom")] = 1;
  }
  if (c.ground_geoms.empty()) root.at("ground_geoms").fail("expected at least one ground geom");

  c.joints = parse_joints(root.at("joints"), m, posture);
  if (root.has("controller")) c.controller = parse_controller(root.at("controller"), c.joints);
  if (c.controller.kind == ControllerConfig::Kind::kSine) {
    const config::Node freq = root.at("frequency");
    const auto f = freq.as_in<std::vector<double>>(kFrequency);
    if (f.size() != 2 || f[1] < f[0]) freq.fail("expected [min_hz, max_hz] with 0 < min_hz <= max_hz");
    c.frequency_min = f[0];
    c.frequency_max = f[1];
  } else if (root.has("frequency")) {
    root.at("frequency").fail("the square_wave controller's frequency is controller.frequency");
  }
  c.contact_groups =
      parse_contact_groups(root.at("contact_groups"), m, robot.geom_is_ground_, robot.geom_group_);
  if (root.has("episode")) parse_episode(root.at("episode"), c.episode);
  if (m.opt.timestep > 0.005 + 1e-12) {
    root.fail("the model's timestep " + std::to_string(m.opt.timestep) + " s exceeds 0.005 s");
  }
  try {
    check_episode_steps("episode.duration", c.episode.duration, m.opt.timestep);
    check_episode_steps("episode.settle", c.episode.settle, m.opt.timestep);
  } catch (const InvalidArgument& e) {
    throw ConfigError(yaml_path + ": " + e.what());
  }

  c.validity.body = c.speed_body;
  c.validity.down_axis = {0, 0, -1};
  if (root.has("validity")) robot.validity_body_id_ = parse_validity(root.at("validity"), m, c.validity);
  if (robot.validity_body_id_ < 0) robot.validity_body_id_ = robot.speed_body_id_;

  if (root.has("noise")) c.noise = NoiseConfig::from_config(root.at("noise"));
  if (root.has("reference")) c.reference = parse_reference(root.at("reference"), c, robot.num_params());
  if (root.has("damages")) parse_damages(root.at("damages"), yaml_path, c);

  robot.body_weight_ = body_weight_of(m);
  if (!(robot.body_weight_ > 0)) root.fail("the model has no weight (zero mass or zero gravity)");
  return robot;
}

RobotModel RobotModel::with_physics(const PhysicsOptions& physics) const {
  if (physics.empty()) return *this;
  RobotModel robot = *this;
  robot.config_.physics = config_.physics.merged(physics);
  std::shared_ptr<mjModel> model = copy_model(*model_);
  physics.apply(*model);
  robot.model_ = model;
  robot.hash_ = io::hex64(io::fnv1a64(robot.config_.physics.to_json().dump(), io::fnv1a64(hash_)));
  return robot;
}

std::string default_robot_path() { return data::data_dir() + "/configs/icub_crawler.yaml"; }

}  // namespace safeite::sim
