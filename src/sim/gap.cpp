// Gap profiles: parsing, the built-in names, draws and the JSON a log records (gap.hpp). Applying a
// profile to a model is gap_apply.cpp.
#include "safeite/sim/gap.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/range.hpp"

namespace safeite::sim {

namespace {

// Beyond an order of magnitude either way a profile describes another robot, not a gap.
Range scale_range() { return Range::closed(0.1, 10.0); }
Range noise_range() { return Range::closed(0.0, 1.0); }  // relative std
Range latency_range() { return Range::count(0, kMaxLatencySteps); }

// Text that a log header will record must be valid UTF-8, as JSON needs: nlohmann's own check, so that
// what passes here is dumped later without a throw.
std::string utf8_text(const config::Node& n) {
  const std::string s = n.as<std::string>();
  try {
    (void)nlohmann::json(s).dump();
  } catch (const nlohmann::json::type_error&) {
    n.fail("expected UTF-8 text");
  }
  return s;
}

// A number or {uniform: [lo, hi]}, each bound in `range`.
GapValue read_value(const config::Node& n, const Range& range) {
  if (n.is_map()) {
    n.expect_keys({"uniform"});
    const config::Node u = n.at("uniform");
    std::vector<double> b;
    if (range.integer) {
      for (int v : u.as_in<std::vector<int>>(range)) b.push_back(v);
    } else {
      b = u.as_in<std::vector<double>>(range);
    }
    if (b.size() != 2) u.fail("expected [lo, hi], got " + std::to_string(b.size()) + " numbers");
    if (b[0] > b[1]) u.fail("expected lo <= hi, got [" + number_text(b[0]) + ", " + number_text(b[1]) + "]");
    return {b[0], b[1], range.integer};
  }
  const double v = range.integer ? n.as_in<int>(range) : n.as_in<double>(range);
  return {v, v, range.integer};
}

// {scale: V, <names_key>: [..]} with the names optional.
GapScale read_scale(const config::Node& n, const char* names_key) {
  n.expect_keys({"scale", names_key});
  GapScale s;
  s.where = n.origin() + ": " + n.path();
  s.factor = read_value(n.at("scale"), scale_range());
  if (n.has(names_key)) {
    const config::Node list = n.at(names_key);
    if (!list.is_sequence() || list.size() == 0)
      list.fail("expected a list of at least one name (omit it for all)");
    for (const config::Node& name : list.items()) s.names.push_back(utf8_text(name));
  }
  return s;
}

template <std::size_t N>
std::array<GapValue, N> read_vector(const config::Node& n, const std::array<Range, N>& ranges) {
  if (!n.is_sequence() || n.size() != N) n.fail("expected a list of " + std::to_string(N) + " numbers");
  std::array<GapValue, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = read_value(n.at(i), ranges[i]);
  return out;
}

GapProfile::Ground read_ground(const config::Node& n) {
  n.expect_keys({"solref", "solimp"});
  GapProfile::Ground g;
  // MuJoCo's positive forms: solref (time constant s, damping ratio); solimp (dmin, dmax, width m,
  // midpoint, power), MuJoCo's own bounds (mjMINIMP, mjMAXIMP) for the impedances.
  const Range imp = Range::closed(0.0001, 0.9999);
  if (n.has("solref"))
    g.solref = read_vector<2>(n.at("solref"), {Range::above_up_to(0, 1), Range::above_up_to(0, 10)});
  if (n.has("solimp"))
    g.solimp =
        read_vector<5>(n.at("solimp"), {imp, imp, Range::above_up_to(0, 1), imp, Range::closed(1, 10)});
  if (!g.solref && !g.solimp) n.fail("expected solref and/or solimp");
  return g;
}

GapProfile::Steps read_steps(const config::Node& n) {
  n.expect_keys({"height", "width", "seed"});
  GapProfile::Steps s;
  s.height = read_value(n.at("height"), Range::above_up_to(0, 0.05));  // m: small steps, not obstacles
  s.width = read_value(n.at("width"), Range::closed(0.05, 2));         // m
  const Range seeds = Range::count(0, 4294967295.0);
  s.seed = n.has("seed") ? read_value(n.at("seed"), seeds) : GapValue{seeds.lo, seeds.hi, true};
  return s;
}

GapProfile::Terrain read_terrain(const config::Node& n) {
  n.expect_keys({"slope", "direction", "steps"});
  GapProfile::Terrain t;
  t.where = n.origin() + ": " + n.path();
  if (n.has("slope")) t.slope = read_value(n.at("slope"), Range::closed(-30, 30));
  if (n.has("direction")) t.direction = read_value(n.at("direction"), Range::closed(-180, 180));
  if (n.has("steps")) t.steps = read_steps(n.at("steps"));
  if (!n.has("slope") && !n.has("steps")) n.fail("expected slope and/or steps");
  return t;
}

void read_sensor_noise(const config::Node& n, GapProfile::Perturbations& p) {
  n.expect_keys({"speed_std", "safety_std"});
  if (n.has("speed_std")) p.speed_noise = read_value(n.at("speed_std"), noise_range());
  if (n.has("safety_std")) p.safety_noise = read_value(n.at("safety_std"), noise_range());
  if (!p.speed_noise && !p.safety_noise) n.fail("expected speed_std and/or safety_std");
}

GapProfile::Perturbations read_perturbations(const config::Node& root) {
  GapProfile::Perturbations p;
  const auto scale = [&](const char* key, const char* names_key, std::optional<GapScale>& out) {
    if (root.has(key)) out = read_scale(root.at(key), names_key);
  };
  scale("mass", "bodies", p.mass);
  scale("friction", "geoms", p.friction);
  scale("joint_damping", "joints", p.joint_damping);
  scale("joint_armature", "joints", p.joint_armature);
  scale("actuator_gain", "actuators", p.actuator_gain);
  scale("torque_limit", "actuators", p.torque_limit);
  if (root.has("latency")) {
    root.at("latency").expect_keys({"steps"});
    p.latency = read_value(root.at("latency").at("steps"), latency_range());
  }
  if (root.has("sensor_noise")) read_sensor_noise(root.at("sensor_noise"), p);
  if (root.has("ground")) p.ground = read_ground(root.at("ground"));
  if (root.has("terrain")) p.terrain = read_terrain(root.at("terrain"));
  return p;
}

GapValue draw_value(const GapValue& v, Rng rng) {
  if (v.fixed()) return v;
  const double x = v.integer
                       ? v.lo + static_cast<double>(rng.below(static_cast<std::uint64_t>(v.hi - v.lo) + 1))
                       : rng.uniform(v.lo, v.hi);
  return {x, x, v.integer};
}

// Calls f(slot, value) on every number of the profile. A number's slot is fixed by its key (not by
// which other keys are present), and it is the index of its draw's stream: adding or removing a key,
// or making a fixed number a range, changes no other number's draw.
template <class P, class F>
void for_each_value(P& p, F f) {
  std::uint64_t slot = 0;
  for (auto* s :
       {&p.mass, &p.friction, &p.joint_damping, &p.joint_armature, &p.actuator_gain, &p.torque_limit}) {
    if (*s) f(slot, (*s)->factor);
    ++slot;
  }
  for (auto* v : {&p.latency, &p.speed_noise, &p.safety_noise}) {
    if (*v) f(slot, **v);
    ++slot;
  }
  for (std::size_t k = 0; k < 2; ++k, ++slot)
    if (p.ground && p.ground->solref) f(slot, (*p.ground->solref)[k]);
  for (std::size_t k = 0; k < 5; ++k, ++slot)
    if (p.ground && p.ground->solimp) f(slot, (*p.ground->solimp)[k]);
  if (p.terrain) {
    f(slot, p.terrain->slope);
    f(slot + 1, p.terrain->direction);
    if (p.terrain->steps) {
      f(slot + 2, p.terrain->steps->height);
      f(slot + 3, p.terrain->steps->width);
      f(slot + 4, p.terrain->steps->seed);
    }
  }
}

nlohmann::json value_json(const GapValue& v) {
  if (!v.fixed()) return {{"uniform", {v.lo, v.hi}}};
  if (v.integer) return static_cast<std::int64_t>(v.lo);  // a steps seed needs more than an int
  return v.lo;
}

template <std::size_t N>
nlohmann::json vector_json(const std::array<GapValue, N>& a) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& v : a) j.push_back(value_json(v));
  return j;
}

void scale_json(nlohmann::json& j, const char* key, const char* names_key, const std::optional<GapScale>& s) {
  if (!s) return;
  j[key] = {{"scale", value_json(s->factor)}};
  if (!s->names.empty()) j[key][names_key] = s->names;
}

}  // namespace

GapProfile GapProfile::parse(const std::string& yaml_text, const std::string& origin) {
  const config::Node root = config::Node::parse(yaml_text, origin);
  root.expect_keys({"name", "description", "mass", "friction", "joint_damping", "joint_armature",
                    "actuator_gain", "torque_limit", "latency", "sensor_noise", "ground", "terrain"});
  GapProfile g;
  g.name_ = utf8_text(root.at("name"));
  if (g.name_.empty() || g.name_.find_first_of("/,\n") != std::string::npos)
    root.at("name").fail("expected a name without '/', ',' or a line break");
  g.description_ = root.has("description") ? utf8_text(root.at("description")) : "";
  g.p_ = read_perturbations(root);
  if (g.empty()) root.fail("expected at least one perturbation (mass, friction, ..., terrain)");
  return g;
}

GapProfile GapProfile::load_file(const std::string& path) {
  if (!io::file_exists(path)) throw ConfigError(path + ": gap profile file not found");
  GapProfile g = parse(io::read_file(path), path);
  g.source_ = path;
  return g;
}

GapProfile GapProfile::from_json(const nlohmann::json& j, const std::string& origin) {
  nlohmann::json body = j;
  const std::string source = body.value("source", "");
  body.erase("source");
  GapProfile g = parse(body.dump(), origin);  // JSON is YAML
  g.source_ = source;
  return g;
}

std::string GapProfile::builtin_dir(const RobotModel& robot) {
  return io::parent_directory(robot.config().file) + "/gaps/" + robot.name();
}

std::vector<std::string> GapProfile::builtin_names(const RobotModel& robot) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(builtin_dir(robot), ec)) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

GapProfile GapProfile::named(const RobotModel& robot, const std::string& name_or_file) {
  if (name_or_file == "none" || name_or_file == "nominal") return GapProfile();
  const std::string builtin = builtin_dir(robot) + "/" + name_or_file + ".yaml";
  GapProfile g;
  if (name_or_file.find('/') == std::string::npos && io::file_exists(builtin)) {
    g = load_file(builtin);
  } else if (io::file_exists(name_or_file)) {
    g = load_file(name_or_file);
  } else {
    std::string known = "nominal";
    for (const auto& n : builtin_names(robot)) known += ", " + n;
    throw ConfigError("unknown gap profile '" + name_or_file + "': not a built-in profile of robot '" +
                      robot.name() + "' (known: " + known + ") and not an existing YAML file");
  }
  g.check_names(robot);
  return g;
}

bool GapProfile::empty() const {
  bool any = false;
  for_each_value(p_, [&](std::uint64_t, const GapValue&) { any = true; });
  return !any;
}

bool GapProfile::resolved() const {
  bool fixed = true;
  for_each_value(p_, [&](std::uint64_t, const GapValue& v) { fixed = fixed && v.fixed(); });
  return fixed;
}

GapProfile GapProfile::draw(const Rng& rng) const {
  GapProfile g = *this;
  for_each_value(g.p_, [&](std::uint64_t slot, GapValue& v) { v = draw_value(v, rng.split(slot)); });
  return g;
}

GapProfile GapProfile::mean() const {
  GapProfile g = *this;
  for_each_value(g.p_, [](std::uint64_t, GapValue& v) {
    const double mid = 0.5 * (v.lo + v.hi);
    v.lo = v.hi = v.integer ? std::round(mid) : mid;
  });
  return g;
}

GapProfile GapProfile::without_sensor_noise() const {
  GapProfile g = *this;
  g.p_.speed_noise.reset();
  g.p_.safety_noise.reset();
  return g;
}

GapProfile GapProfile::draw_for_run(std::uint64_t seed) const {
  return draw(Rng(mix_seed(seed, kGapDrawIndex)));
}

int GapProfile::latency_steps() const {
  return p_.latency ? static_cast<int>(std::lround(p_.latency->value())) : 0;
}

NoiseConfig GapProfile::with_sensor_noise(const NoiseConfig& noise) const {
  if (!noise.enabled()) return noise;
  NoiseConfig n = noise;
  if (p_.speed_noise) n.speed_std = std::hypot(n.speed_std, p_.speed_noise->value());
  if (p_.safety_noise) n.safety_std = std::hypot(n.safety_std, p_.safety_noise->value());
  return n;
}

nlohmann::json GapProfile::to_json() const {
  nlohmann::json j = {{"name", name_}};
  if (!description_.empty()) j["description"] = description_;
  if (!source_.empty()) j["source"] = source_;
  scale_json(j, "mass", "bodies", p_.mass);
  scale_json(j, "friction", "geoms", p_.friction);
  scale_json(j, "joint_damping", "joints", p_.joint_damping);
  scale_json(j, "joint_armature", "joints", p_.joint_armature);
  scale_json(j, "actuator_gain", "actuators", p_.actuator_gain);
  scale_json(j, "torque_limit", "actuators", p_.torque_limit);
  if (p_.latency) j["latency"] = {{"steps", value_json(*p_.latency)}};
  if (p_.speed_noise) j["sensor_noise"]["speed_std"] = value_json(*p_.speed_noise);
  if (p_.safety_noise) j["sensor_noise"]["safety_std"] = value_json(*p_.safety_noise);
  if (p_.ground && p_.ground->solref) j["ground"]["solref"] = vector_json(*p_.ground->solref);
  if (p_.ground && p_.ground->solimp) j["ground"]["solimp"] = vector_json(*p_.ground->solimp);
  if (p_.terrain) {
    j["terrain"] = {{"slope", value_json(p_.terrain->slope)},
                    {"direction", value_json(p_.terrain->direction)}};
    if (const auto& s = p_.terrain->steps) {
      j["terrain"]["steps"] = {
          {"height", value_json(s->height)}, {"width", value_json(s->width)}, {"seed", value_json(s->seed)}};
    }
  }
  return j;
}

}  // namespace safeite::sim
