// The catalogue of malformed inputs (issue 7): every row runs the real `safe-ite` binary on one bad
// input in a fresh directory and asserts (1) the exit code (1: safe-ite rejected the input, 2: the
// command line parser did), (2) a message on stderr naming the problem, and (3) no half-written
// output: every file that existed is unchanged byte for byte and no new file (map, log, temp file)
// appeared. Bridge failures may leave a trial log holding only its header (a valid log, 0 trials).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fixture.hpp"
#include "safeite/ite/trial_log.hpp"

namespace fs = std::filesystem;
using namespace safeite::testing;

namespace {

const std::string kSrc = SAFEITE_SOURCE_DIR;

struct Case {
  std::string name;
  std::vector<std::string> args;
  std::string expect;  // substring of stderr
  int exit_code = 1;
  std::function<void(const fs::path& dir, const fs::path& fixture)> setup = nullptr;
  std::vector<std::string> header_only_logs = {};  // may appear, holding only a header
  std::string known_bug = {};                      // non-empty: skipped, with this reason
};

void copy_in(const fs::path& fixture, const fs::path& dir, const std::string& name,
             const std::string& as = "") {
  fs::copy_file(fixture / name, dir / (as.empty() ? name : as));
}

std::string params(int count, const std::string& value, const std::string& last = "") {
  std::string s;
  for (int i = 0; i < count; ++i) s += (i ? "," : "") + ((i == count - 1 && !last.empty()) ? last : value);
  return s;
}

// The tiny map config with `from` replaced by `to` (the first occurrence).
std::string edited_config(const std::string& from, const std::string& to) {
  std::string c = tiny_map_config();
  const auto at = c.find(from);
  if (at == std::string::npos) throw std::runtime_error("config has no '" + from + "'");
  return c.replace(at, from.size(), to);
}

auto write(const std::string& name, const std::string& text) {
  return [name, text](const fs::path& dir, const fs::path&) { spit(dir / name, text); };
}
auto map_and(const std::string& name, const std::string& text) {
  return [name, text](const fs::path& dir, const fs::path& fx) {
    copy_in(fx, dir, "map.h5");
    if (!name.empty()) spit(dir / name, text);
  };
}
auto map_and_log(const std::string& log_name, std::function<std::string(const std::string&)> edit) {
  return [log_name, edit](const fs::path& dir, const fs::path& fx) {
    copy_in(fx, dir, "map.h5");
    spit(dir / log_name, edit(slurp(fx / "partial.jsonl")));
  };
}
// A copy of the crawler's robot file (model path made absolute) with `extra` appended.
std::string robot_copy(const std::string& extra, const std::string& from = "", const std::string& to = "") {
  std::string y = slurp(kSrc + "/configs/icub_crawler.yaml");
  const auto m = y.find("model: ../models/");
  y.replace(m, std::string("model: ../").size(), "model: " + kSrc + "/");
  const auto d = y.find("\ndamages:");
  if (d != std::string::npos) y = y.substr(0, d + 1);  // the damage files are relative
  if (!from.empty()) y.replace(y.find(from), from.size(), to);
  return y + extra;
}
std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}
std::string bridge(const std::string& answer) { return "while read l; do echo '" + answer + "'; done\n"; }

// Numbers at the edges of their types (issue 22): very large counts, seeds and budgets beyond 64
// bits, values near the double limit, NaN. Each is refused where it enters, naming the flag or the
// file and key, the declared range and the value (docs/reliability.md, "Numbers").
std::vector<Case> number_cases() {
  std::vector<Case> c;
  const auto flag = [&c](const std::string& name, const std::vector<std::string>& args,
                         const std::string& expect,
                         std::function<void(const fs::path&, const fs::path&)> setup = nullptr) {
    c.push_back({name, args, expect, 2, setup});
  };
  // ---- eval
  flag("eval_threads_too_many", {"eval", "--reference", "--threads", "99999"},
       "--threads: expected 0..1024, got 99999");
  flag("eval_seed_beyond_64_bits", {"eval", "--random", "--seed", "99999999999999999999"},
       "--seed: expected 0..18446744073709551615, got 99999999999999999999");
  flag("eval_seed_2_to_the_64", {"eval", "--random", "--seed", "18446744073709551616"},
       "--seed: expected 0..18446744073709551615, got 18446744073709551616");
  flag("eval_count_huge", {"eval", "--random", "--count", "1e12"}, "--count: expected 1..1000000, got 1e12");
  flag("eval_count_fraction", {"eval", "--random", "--count", "2.5"},
       "--count: expected 1..1000000, got 2.5");
  flag("eval_duration_huge", {"eval", "--reference", "--duration", "1e300"},
       "--duration: expected (0, 3600], got 1e300");
  flag("eval_duration_beyond_double", {"eval", "--reference", "--duration", "1e400"},
       "--duration: expected (0, 3600], got 1e400");
  flag("eval_threshold_near_double_limit", {"eval", "--reference", "--threshold", "1.7e308"},
       "--threshold: expected [-1000000000, 1000000000], got 1.7e308");
  // ---- map build, map transfer, experiment
  const std::vector<std::string> build = {"map", "build", "--config", "c.yaml", "--out", "new.h5", "--quiet"};
  auto build_with = [&build](const std::vector<std::string>& more) {
    std::vector<std::string> a = build;
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  const auto tiny = write("c.yaml", tiny_map_config());
  flag("map_evals_huge", build_with({"--evals", "1e12"}), "--evals: expected 1..1000000000, got 1e12", tiny);
  flag("map_evals_beyond_64_bits", build_with({"--evals", "99999999999999999999"}),
       "--evals: expected 1..1000000000, got 99999999999999999999", tiny);
  flag("map_seed_beyond_64_bits", build_with({"--seed", "18446744073709551616"}),
       "--seed: expected 0..18446744073709551615, got 18446744073709551616", tiny);
  flag("map_threads_too_many", build_with({"--threads", "99999"}), "--threads: expected 0..1024, got 99999",
       tiny);
  flag("map_checkpoint_every_fraction", build_with({"--checkpoint-every", "2.5"}),
       "--checkpoint-every: expected 1..1000000000, got 2.5", tiny);
  flag("transfer_threads_too_many",
       {"map", "transfer", "map.h5", "--damage", "locked_hip", "--threads", "5000"},
       "--threads: expected 0..1024, got 5000", map_and("", ""));
  flag("transfer_top_beyond_int", {"map", "transfer", "map.h5", "--damage", "locked_hip", "--top", "1e20"},
       "--top: expected 1..67108864, got 1e20", map_and("", ""));
  flag("experiment_threads_too_many",
       {"experiment", "--config", "e.yaml", "--out", "out", "--threads", "99999"},
       "--threads: expected 0..1024, got 99999", write("e.yaml", "maps: {}\n"));
  flag("experiment_video_seconds_beyond_double",
       {"experiment", "--config", "e.yaml", "--out", "out", "--video-seconds", "1e400"},
       "--video-seconds: expected [0.05, 600], got 1e400", write("e.yaml", "maps: {}\n"));
  // ---- render, videos, view, dashboard, bench
  flag("render_fps_huge", {"render", "--reference", "--fps", "1e9"}, "--fps: expected (0, 240], got 1e9");
  flag("render_seconds_huge", {"render", "--reference", "--seconds", "1e6"},
       "--seconds: expected [0.05, 600], got 1e6");
  flag("render_cell_negative", {"render", "--map", "map.h5", "--cell", "-1"},
       "--cell: expected 0..67108863, got -1", map_and("", ""));
  c.push_back(
      {"render_size_beyond_int",
       {"render", "--reference", "--size", "99999999999x480", "--out", "x.png"},
       "--size: expected WIDTHxHEIGHT with 16..4096 pixels each (e.g. 640x480), got '99999999999x480'"});
  // a log header's numbers are checked where a gait is taken from the log
  const auto header_value = [](const std::string& key, const std::string& value) {
    return map_and_log("log.jsonl", [key, value](std::string s) {
      // the header's last `key` (config.thresholds, not config.adapt.thresholds)
      const std::string k = "\"" + key + "\":";
      const auto at = s.rfind(k, s.find('\n'));
      if (at == std::string::npos) throw std::runtime_error("log header has no " + k);
      const auto from = s.find_first_not_of(" [", at + k.size());
      return s.replace(from, s.find_first_of(",]}", from) - from, value);
    });
  };
  c.push_back({"render_log_episode_duration_huge",
               {"render", "--log", "log.jsonl", "--trial", "1", "--out", "x.png"},
               "log.jsonl: header: robot.episode_duration: expected (0, 3600], got 5000",
               1,
               header_value("episode_duration", "5000")});
  c.push_back({"render_log_threshold_beyond_safety",
               {"render", "--log", "log.jsonl", "--trial", "1", "--out", "x.png"},
               "log.jsonl: header: thresholds[0]: expected [-1000000000, 1000000000], got 1e+300",
               1,
               header_value("thresholds", "1e300")});
  flag("render_trial_huge", {"render", "--log", "full.jsonl", "--trial", "99999999999"},
       "--trial: expected 1..1000, got 99999999999");
  flag("render_threshold_nan", {"render", "--reference", "--threshold", "nan"},
       "--threshold: expected [-1000000000, 1000000000], got nan");
  flag("videos_fps_zero", {"videos", "results", "--fps", "0"}, "--fps: expected (0, 240], got 0");
  flag("view_exit_after_fraction", {"view", "map.h5", "--exit-after", "2.5"},
       "--exit-after: expected 1..1000000000, got 2.5");
  flag("view_seconds_huge", {"view", "map.h5", "--seconds", "1e300"},
       "--seconds: expected (0, 3600], got 1e300");
  flag("dashboard_port_beyond_int", {"dashboard", "--log", "a.jsonl", "--port", "99999999999"},
       "--port: expected 0..65535, got 99999999999");
  flag("bench_gp_cells_huge", {"bench", "gp", "--cells", "1e12"}, "--cells: expected 1..67108864, got 1e12");
  flag("bench_gp_seed_negative", {"bench", "gp", "--seed", "-1"},
       "--seed: expected 0..18446744073709551615, got -1");
  c.push_back({"bench_gp_beyond_memory",
               {"bench", "gp", "--cells", "60000000", "--observations", "1000"},
               "GiB, more than the 8 GiB this benchmark allocates"});
  flag("bench_qd_evals_huge", {"bench", "qd", "--evals", "1e12"},
       "--evals: expected 128..1000000000, got 1e12");
  flag("bench_cvt_centroids_huge", {"bench", "cvt", "--centroids", "1e9"},
       "--centroids: expected 1..4194304, got 1e9");
  // ---- adapt (the lead's flags: only those it refuses cleanly today)
  flag("adapt_seed_beyond_64_bits",
       {"adapt", "--map", "map.h5", "--damage", "locked_hip", "--log", "n.jsonl", "--seed",
        "99999999999999999999"},
       "--seed: expected 0..18446744073709551615, got 99999999999999999999", map_and("", ""));
  // ---- map configs
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> keys = {
      {"evaluations_huge", {"evaluations: 300", "evaluations: 1e12"}},
      {"evaluations_beyond_64_bits", {"evaluations: 300", "evaluations: 99999999999999999999"}},
      {"seed_beyond_64_bits", {"seed: 3", "seed: 99999999999999999999"}},
      {"seed_negative", {"seed: 3", "seed: -1"}},
      {"threads_too_many", {"threads: 1", "threads: 99999"}},
      {"checkpoint_every_zero", {"checkpoint_every: 100", "checkpoint_every: 0"}},
      {"episode_duration_huge", {"episode_duration: 1.0", "episode_duration: 1e300"}},
      {"bins_beyond_int", {"bins: 4", "bins: 99999999999"}},
      {"lower_near_double_limit", {"lower: 1.0", "lower: -1.7e308"}},
      {"batch_size_huge", {"batch_size: 25", "batch_size: 1e12"}},
      {"initial_batch_fraction", {"initial_batch: 50", "initial_batch: 50.5"}},
      {"rate_above_one", {"rate: 1.0", "rate: 1.5"}},
  };
  const std::vector<std::string> expected = {
      "c.yaml: evaluations: expected 1..1000000000, got 1e12",
      "c.yaml: evaluations: expected 1..1000000000, got 99999999999999999999",
      "c.yaml: seed: expected 0..18446744073709551615, got 99999999999999999999",
      "c.yaml: seed: expected 0..18446744073709551615, got -1",
      "c.yaml: threads: expected 0..1024, got 99999",
      "c.yaml: checkpoint_every: expected 1..1000000000, got 0",
      "c.yaml: episode_duration: expected [0, 3600], got 1e300",
      "c.yaml: archive.dimensions[2].bins: expected 1..67108864, got 99999999999",
      "c.yaml: archive.dimensions[2].lower: expected [-1000000000, 1000000000], got -1.7e308",
      "c.yaml: map_elites.batch_size: expected 1..1000000, got 1e12",
      "c.yaml: map_elites.initial_batch: expected 1..1000000, got 50.5",
      "c.yaml: map_elites.variation.rate: expected (0, 1], got 1.5",
  };
  for (std::size_t i = 0; i < keys.size(); ++i) {
    c.push_back({"map_config_" + keys[i].first, build, expected[i], 1,
                 write("c.yaml", edited_config(keys[i].second.first, keys[i].second.second))});
  }
  c.push_back({"map_config_grid_beyond_memory", build, "the grid has more than 67108864 cells", 1,
               write("c.yaml", replace_all(tiny_map_config(), "bins: 3", "bins: 10000"))});
  c.push_back({"map_config_cvt_centroids_huge", build,
               "c.yaml: archive.centroids: expected 1..67108864, got 1e9", 1,
               write("c.yaml", replace_all(replace_all(edited_config("  dimensions:",
                                                                     "  type: cvt\n  centroids: 1e9\n"
                                                                     "  samples: 1e10\n  dimensions:"),
                                                       "bins: 3, ", ""),
                                           "bins: 4, ", ""))});
  // ---- robot and damage files
  const std::vector<std::string> eval_robot = {"eval", "--reference", "--robot", "r.yaml"};
  c.push_back({"eval_robot_episode_huge", eval_robot, "r.yaml: episode.duration: expected (0, 3600], got 1e9",
               1, write("r.yaml", robot_copy("", "duration: 5.0", "duration: 1e9"))});
  c.push_back({"eval_robot_frequency_near_double_limit", eval_robot,
               "r.yaml: frequency[1]: expected (0, 100], got 1.7e308", 1,
               write("r.yaml", robot_copy("", "frequency: [0.5, 1.5]", "frequency: [0.5, 1.7e308]"))});
  c.push_back({"eval_robot_amplitude_beyond_double", eval_robot, "amplitude: expected [0, 100], got 1e999", 1,
               write("r.yaml", robot_copy("", "amplitude: 0.45", "amplitude: 1e999"))});
  c.push_back({"eval_robot_noise_negative", eval_robot, "r.yaml: noise.speed_std: expected [0, 100], got -1",
               1, write("r.yaml", robot_copy("", "speed_std: 0.05", "speed_std: -1"))});
  const std::vector<std::string> eval_damage = {"eval", "--reference", "--damage", "dmg.yaml"};
  c.push_back(
      {"eval_damage_angle_near_double_limit", eval_damage,
       "dmg.yaml: changes[0].angle: expected [-100, 100], got 1.7e308", 1,
       write("dmg.yaml", "name: x\nchanges:\n  - {type: lock_joint, joint: l_knee, angle: 1.7e308}\n")});
  c.push_back(
      {"eval_damage_factor_huge", eval_damage, "dmg.yaml: changes[0].factor: expected [0, 100], got 1e300", 1,
       write("dmg.yaml", "name: x\nchanges:\n  - {type: scale_torque, actuator: l_knee, factor: 1e300}\n")});
  return c;
}

// Gap profiles (docs/reality-gap.md): refused where they enter, naming the file and key.
std::vector<Case> gap_cases() {
  std::vector<Case> c;
  const std::vector<std::string> eval_gap = {"eval", "--reference", "--gap", "g.yaml"};
  const auto gap_file = [](const std::string& body) { return write("g.yaml", "name: g\n" + body); };
  c.push_back(
      {"eval_gap_unknown_name",
       {"eval", "--reference", "--gap", "gap-huge"},
       "unknown gap profile 'gap-huge': not a built-in profile of robot 'icub_crawler' (known: nominal, "
       "gap-easy, gap-hard, gap-medium, gap-steps)"});
  c.push_back({"eval_gap_unknown_key", eval_gap, "g.yaml: unknown key 'frictoin'", 1,
               gap_file("frictoin: {scale: 0.8}\n")});
  c.push_back({"eval_gap_negative_scale", eval_gap, "g.yaml: mass.scale: expected [0.1, 10], got -1", 1,
               gap_file("mass: {scale: -1}\n")});
  c.push_back(
      {"eval_gap_nan_scale", eval_gap, "g.yaml: friction.scale", 1, gap_file("friction: {scale: .nan}\n")});
  c.push_back({"eval_gap_absurd_scale", eval_gap, "g.yaml: joint_damping.scale: expected [0.1, 10], got 1000",
               1, gap_file("joint_damping: {scale: 1000}\n")});
  c.push_back({"eval_gap_latency_too_long", eval_gap, "g.yaml: latency.steps: expected 0..100, got 5000", 1,
               gap_file("latency: {steps: 5000}\n")});
  c.push_back({"eval_gap_range_reversed", eval_gap, "g.yaml: mass.scale.uniform: expected lo <= hi", 1,
               gap_file("mass: {scale: {uniform: [1.2, 0.8]}}\n")});
  c.push_back({"eval_gap_unknown_body", eval_gap, "g.yaml: mass: unknown body 'tail' in the robot model", 1,
               gap_file("mass: {scale: 1.1, bodies: [tail]}\n")});
  c.push_back({"eval_gap_unknown_joint", eval_gap, "g.yaml: joint_armature: unknown joint 'wing'", 1,
               gap_file("joint_armature: {scale: 1.1, joints: [wing]}\n")});
  c.push_back({"adapt_gap_unknown_actuator",
               {"adapt", "--map", "map.h5", "--damage", "locked_hip", "--gap", "g.yaml", "--log", "n.jsonl"},
               "g.yaml: torque_limit: unknown actuator 'jet'",
               1,
               map_and("g.yaml", "name: g\ntorque_limit: {scale: 0.9, actuators: [jet]}\n")});
  c.push_back({"adapt_gap_on_a_bridge",
               {"adapt", "--map", "map.h5", "--robot-mode", "bridge", "--robot-cmd", "true", "--gap",
                "gap-easy", "--log", "b.jsonl"},
               "--gap perturbs the simulated robot: it needs --robot-mode sim",
               1,
               map_and("", "")});
  c.push_back({"transfer_gap_bad_slope",
               {"map", "transfer", "map.h5", "--damage", "locked_hip", "--gap", "g.yaml"},
               "g.yaml: terrain.slope: expected [-30, 30], got 60",
               1,
               map_and("g.yaml", "name: g\nterrain: {slope: 60}\n")});
  c.push_back({"render_gap_missing_file",
               {"render", "--reference", "--gap", "nosuch.yaml", "--out", "x.png"},
               "unknown gap profile 'nosuch.yaml'"});
  return c;
}

// The robot file's `physics:` block (docs/robot.md, "Physics settings"): every bad value refused
// where the file is loaded, naming the file, the key and the value.
std::vector<Case> physics_cases() {
  std::vector<Case> c;
  const std::vector<std::string> eval_robot = {"eval", "--reference", "--robot", "r.yaml"};
  const auto physics = [](const std::string& block) {
    return write("r.yaml", robot_copy("physics: " + block + "\n"));
  };
  c.push_back({"eval_robot_physics_iterations_zero", eval_robot,
               "r.yaml: physics.iterations: expected 1..1000, got 0", 1, physics("{iterations: 0}")});
  c.push_back({"eval_robot_physics_iterations_huge", eval_robot,
               "r.yaml: physics.iterations: expected 1..1000, got 1e9", 1, physics("{iterations: 1e9}")});
  c.push_back({"eval_robot_physics_tolerance_negative", eval_robot,
               "r.yaml: physics.tolerance: expected [0, 1], got -1e-8", 1, physics("{tolerance: -1e-8}")});
  c.push_back({"eval_robot_physics_iterations_fraction", eval_robot,
               "r.yaml: physics.iterations: expected 1..1000, got 0.5", 1, physics("{iterations: 0.5}")});
  c.push_back({"eval_robot_physics_noslip_tolerance_nan", eval_robot,
               "r.yaml: physics.noslip_tolerance: expected [0, 1], got .nan", 1,
               physics("{noslip_tolerance: .nan}")});
  c.push_back({"eval_robot_physics_noslip_negative", eval_robot,
               "r.yaml: physics.noslip_iterations: expected 0..1000, got -1", 1,
               physics("{noslip_iterations: -1}")});
  c.push_back({"eval_robot_physics_solver_unknown", eval_robot,
               "r.yaml: physics.solver: unknown solver 'dantzig' (expected one of pgs, cg, newton)", 1,
               physics("{solver: dantzig}")});
  c.push_back({"eval_robot_physics_cone_unknown", eval_robot,
               "r.yaml: physics.cone: unknown cone 'round' (expected one of pyramidal, elliptic)", 1,
               physics("{cone: round}")});
  c.push_back({"eval_robot_physics_timestep_not_offered", eval_robot,
               "r.yaml: unknown key 'physics.timestep'", 1, physics("{timestep: 0.002}")});
  c.push_back({"eval_robot_physics_not_a_mapping", eval_robot, "r.yaml: physics: expected a mapping", 1,
               physics("fast")});
  c.push_back({"robot_check_physics_solver_unknown",
               {"robot", "check", "r.yaml"},
               "r.yaml: physics.solver: unknown solver 'gauss'",
               1,
               physics("{solver: gauss}")});
  // The same block in a map config (the map's evaluations only): the same parser, naming the map config.
  const std::vector<std::string> build = {"map", "build", "--config", "c.yaml", "--out", "new.h5", "--quiet"};
  const auto map_physics = [](const std::string& block) {
    return write("c.yaml", tiny_map_config() + "physics: " + block + "\n");
  };
  c.push_back({"map_config_physics_iterations_zero", build,
               "c.yaml: physics.iterations: expected 1..1000, got 0", 1, map_physics("{iterations: 0}")});
  c.push_back({"map_config_physics_tolerance_above_one", build,
               "c.yaml: physics.tolerance: expected [0, 1], got 2", 1, map_physics("{tolerance: 2}")});
  c.push_back({"map_config_physics_solver_unknown", build,
               "c.yaml: physics.solver: unknown solver 'dantzig' (expected one of pgs, cg, newton)", 1,
               map_physics("{solver: dantzig}")});
  c.push_back({"map_config_physics_timestep_not_offered", build, "c.yaml: unknown key 'physics.timestep'", 1,
               map_physics("{timestep: 0.002}")});
  c.push_back({"map_config_physics_not_a_mapping", build, "c.yaml: physics: expected a mapping", 1,
               map_physics("[pgs]")});
  return c;
}

// `robot init` and `robot check` (docs/your-robot.md): refused before any file is written.
std::vector<Case> robot_init_cases() {
  std::vector<Case> c;
  const auto init = [](const std::string& model) {
    return std::vector<std::string>{"robot", "init", model, "--out", "r.yaml"};
  };
  c.push_back({"robot_init_model_missing", init("missing.xml"), "missing.xml: model file not found"});
  c.push_back({"robot_init_model_does_not_compile", init("m.xml"), "m.xml: MuJoCo cannot compile the model: ",
               1, write("m.xml", "<mujoco><worldbody><geom type='sphere'/></worldbody></mujoco>\n")});
  c.push_back({"robot_init_no_free_joint", init("m.xml"),
               "m.xml: the model has no free joint; a robot file needs a floating base", 1,
               write("m.xml",
                     "<mujoco><worldbody><body name='b'><joint name='j'/><geom size='0.1'/></body>"
                     "</worldbody></mujoco>\n")});
  c.push_back({"robot_init_out_exists", init(kSrc + "/models/hexapod.xml"),
               "'r.yaml' exists (robot init never overwrites a file; use --force)", 1,
               write("r.yaml", "name: mine\n")});
  c.push_back({"robot_init_urdf_world_link", init("m.urdf"), "fixes its base to a link named 'world'", 1,
               write("m.urdf",
                     "<robot name='r'><link name='world'/><link name='base'/>"
                     "<joint name='fix' type='fixed'><parent link='world'/><child link='base'/></joint>"
                     "</robot>\n")});
  c.push_back({"robot_init_no_out", {"robot", "init", "m.xml"}, "--out is required", 2});
  c.push_back({"robot_check_missing", {"robot", "check", "missing.yaml"}, "missing.yaml", 1});
  c.push_back({"robot_check_gaits_negative",
               {"robot", "check", "icub_crawler", "--gaits", "-1"},
               "--gaits: expected 0..100000, got -1",
               2});
  return c;
}

std::vector<Case> catalogue() {
  const std::string p37 = params(37, "0.5");
  std::vector<Case> c;
  // ---- top level and eval
  c.push_back({"unknown_subcommand", {"bogus"}, "unknown command 'bogus' for 'safe-ite' (commands: ", 2});
  c.push_back({"unknown_map_subcommand", {"map", "bogus"}, "unknown command 'bogus' for 'safe-ite map'", 2});
  c.push_back({"bad_log_level", {"--log-level", "loud", "eval", "--reference"}, "unknown log level 'loud'"});
  c.push_back({"eval_no_mode", {"eval"}, "exactly one of --params, --random, --reference"});
  c.push_back({"eval_params_wrong_count", {"eval", "--params", "0.5,0.5"}, "expected 37 values"});
  c.push_back({"eval_params_above_one",
               {"eval", "--params", params(37, "1.5")},
               "--params: value 0: expected [0, 1], got 1.5"});
  c.push_back({"eval_params_negative",
               {"eval", "--params", params(37, "0.5", "-0.1")},
               "--params: value 36: expected [0, 1], got -0.1"});
  c.push_back({"eval_params_nan",
               {"eval", "--params", params(37, "nan")},
               "--params: value 0: expected [0, 1], got nan"});
  c.push_back({"eval_params_not_a_number",
               {"eval", "--params", params(37, "0.5", "abc")},
               "--params: value 36: expected [0, 1], got 'abc'"});
  c.push_back({"eval_params_beyond_a_double",
               {"eval", "--params", params(37, "0.5", "1e400")},
               "--params: value 36: expected [0, 1], got 1e400"});
  c.push_back({"eval_params_empty_value", {"eval", "--params", "0.5,,0.5"}, "empty value"});
  c.push_back(
      {"eval_unknown_damage", {"eval", "--reference", "--damage", "nosuch"}, "unknown damage 'nosuch'"});
  c.push_back({"eval_missing_robot", {"eval", "--reference", "--robot", "missing.yaml"}, "missing.yaml", 1});
  c.push_back(
      {"eval_damage_unknown_joint",
       {"eval", "--reference", "--damage", "dmg.yaml"},
       "unknown joint 'no_such_joint'",
       1,
       write("dmg.yaml", "name: x\nchanges:\n  - {type: lock_joint, joint: no_such_joint, angle: 1}\n")});
  c.push_back({"eval_damage_unknown_type",
               {"eval", "--reference", "--damage", "dmg.yaml"},
               "unknown damage type 'explode'",
               1,
               write("dmg.yaml", "name: x\nchanges:\n  - {type: explode}\n")});
  c.push_back({"eval_damage_bad_yaml",
               {"eval", "--reference", "--damage", "dmg.yaml"},
               "malformed YAML",
               1,
               write("dmg.yaml", "name: x\nchanges: [\n")});
  c.push_back({"eval_damage_nan_angle",
               {"eval", "--reference", "--damage", "dmg.yaml"},
               "angle",
               1,
               write("dmg.yaml", "name: x\nchanges:\n  - {type: lock_joint, joint: l_knee, angle: .nan}\n")});
  c.push_back({"eval_duration_negative",
               {"eval", "--reference", "--duration", "-1"},
               "--duration: expected (0, 3600], got -1",
               2});
  c.push_back(
      {"eval_count_zero", {"eval", "--random", "--count", "0"}, "--count: expected 1..1000000, got 0", 2});
  c.push_back({"eval_robot_unknown_key",
               {"eval", "--reference", "--robot", "r.yaml"},
               "unknown key 'colour'",
               1,
               write("r.yaml", robot_copy("colour: red\n"))});
  c.push_back({"eval_robot_wrong_type",
               {"eval", "--reference", "--robot", "r.yaml"},
               "frequency: expected a list",
               1,
               write("r.yaml", robot_copy("", "frequency: [0.5, 1.5]", "frequency: fast"))});
  c.push_back({"eval_robot_unknown_joint",
               {"eval", "--reference", "--robot", "r.yaml"},
               "unknown joint 'l_kneee'",
               1,
               write("r.yaml", robot_copy("", "name: l_knee,", "name: l_kneee,"))});
  // ---- map build: configs
  const std::vector<std::string> build = {"map", "build", "--config", "c.yaml", "--out", "new.h5", "--quiet"};
  c.push_back(
      {"map_config_missing", {"map", "build", "--config", "none.yaml", "--out", "new.h5"}, "none.yaml", 2});
  c.push_back({"map_config_bad_yaml", build, "malformed YAML", 1, write("c.yaml", "robot: [\n")});
  c.push_back({"map_config_empty", build, "c.yaml", 1, write("c.yaml", "")});
  c.push_back({"map_config_unknown_key", build, "unknown key 'colour'", 1,
               write("c.yaml", tiny_map_config() + "colour: blue\n")});
  c.push_back({"map_config_unknown_descriptor", build, "unknown measure 'left_elbow'", 1,
               write("c.yaml", edited_config("name: left_arm", "name: left_elbow"))});
  c.push_back(
      {"map_config_unknown_measure", build, "unknown measure 'happiness'", 1,
       write("c.yaml", edited_config("measures: [speed, safety]", "measures: [speed, safety, happiness]"))});
  c.push_back({"map_config_bins_wrong_type", build,
               "c.yaml: archive.dimensions[2].bins: expected 1..67108864, got 'four'", 1,
               write("c.yaml", edited_config("bins: 4", "bins: four"))});
  c.push_back({"map_config_bins_zero", build, "bins: expected 1..67108864, got 0", 1,
               write("c.yaml", edited_config("bins: 4", "bins: 0"))});
  c.push_back({"map_config_bounds_reversed", build, "expected lower < upper", 1,
               write("c.yaml", edited_config("lower: 0.0, upper: 1.0", "lower: 1.0, upper: 0.0"))});
  c.push_back({"map_config_nan_sigma", build, "map_elites.variation.sigma: expected (0, 100], got .nan", 1,
               write("c.yaml", edited_config("sigma: 0.1", "sigma: .nan"))});
  c.push_back({"map_config_unknown_operator", build, "'crossover'", 1,
               write("c.yaml", edited_config("operator: gaussian", "operator: crossover"))});
  c.push_back({"map_config_percentile_out_of_range", build, "percentile: expected [0, 100], got 150", 1,
               write("c.yaml", edited_config("percentile: 50", "percentile: 150"))});
  c.push_back({"map_config_threshold_measure", build, "must be one of archive.measures", 1,
               write("c.yaml", edited_config("measure: safety,", "measure: peak_force,"))});
  c.push_back({"map_config_missing_robot", build, "nowhere.yaml", 1,
               write("c.yaml",
                     edited_config("robot: " + kSrc + "/configs/icub_crawler.yaml", "robot: nowhere.yaml"))});
  c.push_back({"map_config_negative_evaluations", build, "evaluations", 1,
               write("c.yaml", edited_config("evaluations: 300", "evaluations: -3"))});
  c.push_back({"map_config_gap_unknown", build, "unknown gap profile 'gap-extreme'", 1,
               write("c.yaml", tiny_map_config() + "gap: gap-extreme\n")});
  c.push_back({"map_config_gap_not_text", build, "c.yaml: gap:", 1,
               write("c.yaml", tiny_map_config() + "gap: [gap-easy]\n")});
  c.push_back({"map_gap_flag_unknown",
               {"map", "build", "--config", "c.yaml", "--out", "new.h5", "--gap", "gap-extreme", "--quiet"},
               "unknown gap profile 'gap-extreme'",
               1,
               write("c.yaml", tiny_map_config())});
  // ---- map build: flags and output files
  c.push_back({"map_evals_negative",
               {"map", "build", "--config", "c.yaml", "--out", "new.h5", "--evals", "-5"},
               "--evals",
               2,
               write("c.yaml", tiny_map_config())});
  c.push_back({"map_evals_not_a_number",
               {"map", "build", "--config", "c.yaml", "--out", "new.h5", "--evals", "x"},
               "--evals",
               2,
               write("c.yaml", tiny_map_config())});
  c.push_back({"map_threads_negative",
               {"map", "build", "--config", "c.yaml", "--out", "new.h5", "--threads", "-1"},
               "--threads",
               2,
               write("c.yaml", tiny_map_config())});
  c.push_back({"map_out_exists",
               {"map", "build", "--config", "c.yaml", "--out", "map.h5", "--quiet"},
               "exists; pass --resume",
               1,
               map_and("c.yaml", tiny_map_config())});
  // A missing folder of --out is made (as experiment --out's); one that cannot be, because a file
  // has its name, is refused with that name.
  c.push_back({"map_out_dir_is_a_file",
               {"map", "build", "--config", "c.yaml", "--out", "c.yaml/new.h5", "--quiet"},
               "c.yaml: cannot create directory",
               1,
               write("c.yaml", tiny_map_config())});
  c.push_back({"map_resume_missing",
               {"map", "build", "--config", "c.yaml", "--out", "new.h5", "--resume"},
               "--resume needs an existing map",
               1,
               write("c.yaml", tiny_map_config())});
  c.push_back({"map_resume_and_overwrite",
               {"map", "build", "--config", "c.yaml", "--out", "map.h5", "--resume", "--overwrite"},
               "exclude each other",
               1,
               map_and("c.yaml", tiny_map_config())});
  c.push_back(
      {"map_resume_other_seed",
       {"map", "build", "--config", "c.yaml", "--out", "map.h5", "--resume", "--seed", "9", "--evals", "400"},
       "built with seed 3, not 9",
       1,
       map_and("c.yaml", tiny_map_config())});
  c.push_back({"map_resume_other_grid",
               {"map", "build", "--config", "c.yaml", "--out", "map.h5", "--resume", "--evals", "400"},
               "grid or measures differ",
               1,
               map_and("c.yaml", edited_config("bins: 4", "bins: 5"))});
  c.push_back({"map_resume_other_robot",
               {"map", "build", "--config", "c.yaml", "--out", "map.h5", "--resume", "--evals", "400"},
               "another robot model",
               1,
               [](const fs::path& dir, const fs::path& fx) {
                 copy_in(fx, dir, "map.h5");
                 spit(dir / "r.yaml", robot_copy("# a different robot file\n"));
                 spit(dir / "c.yaml", tiny_map_config(3, 300, (dir / "r.yaml").string()));
               }});
  c.push_back({"map_resume_plain_archive",
               {"map", "build", "--config", "c.yaml", "--out", "empty_map.h5", "--resume", "--evals", "400"},
               "not a checkpoint",
               1,
               [](const fs::path& dir, const fs::path& fx) {
                 copy_in(fx, dir, "empty_map.h5");
                 spit(dir / "c.yaml", tiny_map_config());
               }});
  c.push_back({"map_resume_truncated",
               {"map", "build", "--config", "c.yaml", "--out", "map.h5", "--resume", "--evals", "400"},
               "corrupt or truncated",
               1,
               [](const fs::path& dir, const fs::path& fx) {
                 spit(dir / "map.h5", slurp(fx / "map.h5").substr(0, 3000));
                 spit(dir / "c.yaml", tiny_map_config());
               }});
  c.push_back({"map_resume_done",
               {"map", "build", "--config", "c.yaml", "--out", "map.h5", "--resume"},
               "already has 300 evaluations",
               1,
               map_and("c.yaml", tiny_map_config())});
  // ---- map show / export: corrupt files
  auto truncated = [](const fs::path& dir, const fs::path& fx) {
    spit(dir / "bad.h5", slurp(fx / "map.h5").substr(0, 3000));
  };
  auto flipped = [](const fs::path& dir, const fs::path& fx) {
    std::string bytes = slurp(fx / "map.h5");
    for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 200; ++i)
      bytes[i] = static_cast<char>(~bytes[i]);
    spit(dir / "bad.h5", bytes);
  };
  c.push_back({"show_missing", {"map", "show", "nofile.h5"}, "nofile.h5: no such file"});
  c.push_back({"show_empty_file", {"map", "show", "bad.h5"}, "not an HDF5 file", 1, write("bad.h5", "")});
  c.push_back(
      {"show_text_file", {"map", "show", "bad.h5"}, "not an HDF5 file", 1, write("bad.h5", "hello\n")});
  c.push_back({"show_truncated", {"map", "show", "bad.h5"}, "corrupt or truncated", 1, truncated});
  c.push_back({"show_corrupt_bytes", {"map", "show", "bad.h5"}, "bad.h5", 1, flipped});
  c.push_back({"show_unknown_speed_measure",
               {"map", "show", "map.h5", "--speed-measure", "nosuch"},
               "nosuch",
               1,
               map_and("", "")});
  c.push_back({"show_hdf5_global_heap_loop",
               {"map", "show", "bad.h5"},
               "bad.h5: archive format version 1",
               1,
               [](const fs::path& dir, const fs::path&) {
                 fs::copy_file(kSrc + "/tests/bad_inputs/data/hdf5_global_heap_loop.map", dir / "bad.h5");
               },
               {}});
  c.push_back({"show_hdf5_global_heap_overlap",
               {"map", "show", "bad.h5"},
               "bad.h5: archive format version 1",
               1,
               [](const fs::path& dir, const fs::path&) {
                 fs::copy_file(kSrc + "/tests/bad_inputs/data/hdf5_global_heap_overlap.map", dir / "bad.h5");
               },
               {}});
  c.push_back({"export_corrupt", {"map", "export", "bad.h5", "--csv", "out.csv"}, "bad.h5", 1, flipped});
  c.push_back({"export_csv_dir_missing",
               {"map", "export", "map.h5", "--csv", "nodir/out.csv"},
               "nodir/",
               1,
               map_and("", "")});
  c.push_back({"transfer_unknown_damage",
               {"map", "transfer", "map.h5", "--damage", "broken_wing"},
               "broken_wing",
               1,
               map_and("", "")});
  c.push_back({"transfer_top_zero",
               {"map", "transfer", "map.h5", "--damage", "locked_hip", "--top", "0"},
               "--top: expected 1..67108864, got 0",
               2,
               map_and("", "")});
  c.push_back({"transfer_csv_dir_missing",
               {"map", "transfer", "map.h5", "--damage", "locked_hip", "--csv", "nodir/t.csv"},
               "nodir/",
               1,
               map_and("", "")});
  c.push_back({"transfer_corrupt_map",
               {"map", "transfer", "bad.h5", "--damage", "locked_hip"},
               "bad.h5",
               1,
               flipped});
  c.push_back({"export_no_csv", {"map", "export", "map.h5"}, "--csv is required", 2, map_and("", "")});
  // ---- adapt: maps, damages, flags
  const std::vector<std::string> adapt = {"adapt",    "--map", "map.h5", "--damage",  "locked_hip",
                                          "--trials", "5",     "--log",  "new.jsonl", "--quiet"};
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& more) {
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  c.push_back({"adapt_map_missing", with(adapt, {}), "map.h5", 2});
  c.push_back({"adapt_map_truncated", with(adapt, {}), "corrupt or truncated", 1,
               [](const fs::path& dir, const fs::path& fx) {
                 spit(dir / "map.h5", slurp(fx / "map.h5").substr(0, 3000));
               }});
  c.push_back({"adapt_map_empty_archive", with(adapt, {}), "the map is empty", 1,
               [](const fs::path& dir, const fs::path& fx) { copy_in(fx, dir, "empty_map.h5", "map.h5"); }});
  c.push_back({"adapt_map_other_robot", with(adapt, {"--robot", kSrc + "/tests/data/robots/quadruped.yaml"}),
               "built for another robot model", 1, map_and("", "")});
  c.push_back({"adapt_unknown_damage",
               {"adapt", "--map", "map.h5", "--damage", "no_such", "--log", "new.jsonl"},
               "unknown damage 'no_such'",
               1,
               map_and("", "")});
  c.push_back({"adapt_damage_unknown_joint",
               {"adapt", "--map", "map.h5", "--damage", "d.yaml", "--log", "new.jsonl"},
               "unknown joint 'elbow9'",
               1,
               map_and("d.yaml", "name: x\nchanges:\n  - {type: passive_joint, joint: elbow9}\n")});
  c.push_back({"adapt_no_damage",
               {"adapt", "--map", "map.h5", "--log", "new.jsonl"},
               "needs --damage",
               1,
               map_and("", "")});
  c.push_back({"adapt_unknown_algo", with(adapt, {"--algo", "bogus"}), "--algo", 2, map_and("", "")});
  c.push_back({"adapt_no_log",
               {"adapt", "--map", "map.h5", "--damage", "locked_hip"},
               "--log LOG.jsonl is required",
               1,
               map_and("", "")});
  c.push_back({"adapt_log_exists",
               {"adapt", "--map", "map.h5", "--damage", "locked_hip", "--log", "full.jsonl"},
               "already exists",
               1,
               [](const fs::path& dir, const fs::path& fx) {
                 copy_in(fx, dir, "map.h5");
                 copy_in(fx, dir, "full.jsonl");
               }});
  c.push_back({"adapt_threshold_nan", with(adapt, {"--threshold", "nan"}),
               "--threshold: expected [-1000000000, 1000000000], got nan", 2, map_and("", "")});
  c.push_back({"adapt_trials_zero", with(adapt, {"--trials", "0"}), "--trials: expected 1..1000, got 0", 2,
               map_and("", "")});
  c.push_back({"adapt_delta_out_of_range", with(adapt, {"--algo", "site-delta", "--delta", "2"}),
               "--delta: expected [0, 1], got 2", 2, map_and("", "")});
  // Absurd but well-formed numbers: refused at the flag, with the range each key declares.
  c.push_back({"adapt_threshold_huge", with(adapt, {"--threshold", "1.7e308"}),
               "--threshold: expected [-1000000000, 1000000000], got 1.7e308", 2, map_and("", "")});
  c.push_back({"adapt_trials_huge", with(adapt, {"--trials", "1e12"}), "--trials: expected 1..1000, got 1e12",
               2, map_and("", "")});
  c.push_back({"adapt_trials_fraction", with(adapt, {"--trials", "2.5"}), "--trials: expected 1..1000", 2,
               map_and("", "")});
  c.push_back({"adapt_kappa_huge", with(adapt, {"--kappa", "1e308"}),
               "--kappa: expected [0, 1000], got 1e308", 2, map_and("", "")});
  c.push_back({"adapt_timeout_huge", with(adapt, {"--timeout", "1e308"}), "--timeout: expected (0, 86400]", 2,
               map_and("", "")});
  c.push_back({"adapt_revalidate_huge", with(adapt, {"--revalidate", "1e9"}),
               "--revalidate: expected 0..100, got 1e9", 2, map_and("", "")});
  c.push_back({"adapt_revalidate_noise_free_on_a_bridge",
               with(adapt, {"--robot-mode", "bridge", "--robot-cmd", "true", "--revalidate-noise-free", "1"}),
               "noise-free re-runs need the simulated robot", 1, map_and("", "")});
  c.push_back({"adapt_revalidate_config_key", with(adapt, {"--config", "r.yaml"}),
               "r.yaml: revalidation.noisy: expected 0..100, got -2", 1,
               map_and("r.yaml", "revalidation: {noisy: -2}\n")});
  c.push_back({"adapt_param_budget_beyond_double",
               with(adapt, {"--algo", "site-budget", "--param", "budget=1e400"}), "--param budget=1e400: ", 1,
               map_and("", "")});
  c.push_back(
      {"adapt_param_budget_above_trials", with(adapt, {"--algo", "site-budget", "--param", "budget=31"}),
       "budget (expected unsafe trials over the run; at most the run's trials): expected [0, 5], got 31", 1,
       map_and("", "")});
  // The baselines' options (issue 23): B a count within the run's trials, cbo's set and length-scale.
  c.push_back(
      {"adapt_param_stop_b_above_trials", with(adapt, {"--algo", "site-stop-b", "--param", "stop_b=31"}),
       "stop_b (unsafe trials before the safest cell only; at most the run's trials): expected 0..5, got 31",
       1, map_and("", "")});
  c.push_back({"adapt_param_stop_b_fraction", with(adapt, {"--algo", "site-stop-b", "--param", "stop_b=1.5"}),
               "stop_b: expected 0..1000, got 1.5", 1, map_and("", "")});
  c.push_back({"adapt_param_cbo_candidates_zero",
               with(adapt, {"--algo", "cbo", "--param", "cbo_candidates=0"}),
               "cbo_candidates: expected 1..200000, got 0", 1, map_and("", "")});
  c.push_back({"adapt_param_cbo_length_scale_tiny",
               with(adapt, {"--algo", "cbo", "--param", "cbo_length_scale=1e-9"}),
               "cbo_length_scale (0: sqrt(n / 6)): expected [0.0001, 100], got 1e-09", 1, map_and("", "")});
  c.push_back({"adapt_param_unknown_key", with(adapt, {"--param", "colour=red"}),
               "error: --param colour=red: unknown adapt key 'colour'", 1, map_and("", "")});
  c.push_back({"adapt_param_named_once", with(adapt, {"--param", "kappa=-1"}),
               "error: --param kappa=-1: kappa: expected [0, 1000], got -1", 1, map_and("", "")});
  c.push_back({"adapt_param_without_value", with(adapt, {"--param", "budget"}), "--param: expected KEY=VALUE",
               1, map_and("", "")});
  c.push_back({"adapt_unknown_robot_mode", with(adapt, {"--robot-mode", "drone"}), "--robot-mode", 2,
               map_and("", "")});
  c.push_back({"adapt_unknown_robot", with(adapt, {"--robot", "drone"}), "--robot", 2, map_and("", "")});
  // ---- renamed flags: the old spellings are refused with the new one (CHANGELOG "Renamed flags")
  for (const std::string mode : {"sim", "bridge", "manual"}) {
    c.push_back({"renamed_robot_" + mode, with(adapt, {"--robot", mode}), "use --robot-mode " + mode, 2,
                 map_and("", "")});
  }
  c.push_back({"renamed_robot_config", with(adapt, {"--robot-config", "icub_crawler"}), "use --robot FILE", 2,
               map_and("", "")});
  c.push_back({"renamed_resume_log",
               {"adapt", "--map", "map.h5", "--damage", "locked_hip", "--resume", "log.jsonl", "--quiet"},
               "--log log.jsonl --resume",
               2,
               map_and_log("log.jsonl", [](const std::string& s) { return s; })});
  // ---- adapt: --config files
  c.push_back({"adapt_config_unknown_key", with(adapt, {"--config", "a.yaml"}), "unknown key 'adapt.colour'",
               1, map_and("a.yaml", "adapt: {colour: 1}\n")});
  c.push_back({"adapt_config_trials_huge", with(adapt, {"--config", "a.yaml"}),
               "adapt.stopping.max_trials: expected 1..1000, got 1e9", 1,
               map_and("a.yaml", "adapt: {stopping: {max_trials: 1e9}}\n")});
  c.push_back({"adapt_config_budget_huge", with(adapt, {"--config", "a.yaml"}),
               "adapt.budget: expected [0, 1000], got 1e308", 1,
               map_and("a.yaml", "adapt: {algorithm: site-budget, budget: 1e308}\n")});
  c.push_back({"adapt_config_tiny_length_scale", with(adapt, {"--config", "a.yaml"}),
               "adapt.length_scale: expected [0.0001, 1000], got 1e-308", 1,
               map_and("a.yaml", "adapt: {length_scale: 1e-308}\n")});
  c.push_back({"adapt_config_threshold_huge", with(adapt, {"--config", "a.yaml"}),
               "adapt.thresholds[0]: expected [-1000000000, 1000000000], got 1.7e308", 1,
               map_and("a.yaml", "adapt: {thresholds: [1.7e308]}\n")});
  c.push_back({"adapt_config_wrong_type", with(adapt, {"--config", "a.yaml"}),
               "adapt.length_scale: expected [0.0001, 1000], got 'big'", 1,
               map_and("a.yaml", "adapt: {length_scale: big}\n")});
  c.push_back({"adapt_config_negative_noise", with(adapt, {"--config", "a.yaml"}),
               "adapt.noise: expected [0, 1000000], got -1", 1, map_and("a.yaml", "adapt: {noise: -1}\n")});
  c.push_back({"adapt_config_zero_trials", with(adapt, {"--config", "a.yaml"}),
               "adapt.stopping.max_trials: expected 1..1000, got 0", 1,
               map_and("a.yaml", "adapt: {stopping: {max_trials: 0}}\n")});
  c.push_back({"adapt_config_unknown_algorithm", with(adapt, {"--config", "a.yaml"}), "'ucb'", 1,
               map_and("a.yaml", "adapt: {algorithm: ucb}\n")});
  c.push_back({"adapt_config_unknown_safety_measure", with(adapt, {"--config", "a.yaml"}), "'nosuch'", 1,
               map_and("a.yaml", "safety_measures: [nosuch]\n")});
  c.push_back({"adapt_config_bad_yaml", with(adapt, {"--config", "a.yaml"}), "malformed YAML", 1,
               map_and("a.yaml", "adapt: {noise: [\n")});
  // ---- adapt --resume: logs
  const std::vector<std::string> resume_base = {"adapt", "--map",     "map.h5",   "--damage", "locked_hip",
                                                "--log", "log.jsonl", "--resume", "--quiet"};
  const std::vector<std::string> resume = with(resume_base, {"--algo", "site", "--trials", "5"});
  auto keep = [](const std::string& s) { return s; };
  c.push_back({"resume_log_missing", resume, "log.jsonl", 1, map_and("", "")});
  c.push_back({"resume_log_empty", resume, "no complete header line", 1,
               map_and_log("log.jsonl", [](const std::string&) { return std::string(); })});
  c.push_back({"resume_log_torn_header", resume, "no complete header line", 1,
               map_and_log("log.jsonl", [](const std::string& s) { return s.substr(0, s.find('\n') / 2); })});
  c.push_back({"resume_log_corrupt_middle_line", resume, "line 2: corrupt line", 1,
               map_and_log("log.jsonl", [](const std::string& s) {
                 const auto first = s.find('\n') + 1;
                 const auto second = s.find('\n', first);
                 return s.substr(0, first) + "{\"type\": \"trial\", garbage" + s.substr(second);
               })});
  c.push_back(
      {"resume_log_missing_trial", resume, "line 2", 1, map_and_log("log.jsonl", [](const std::string& s) {
         const auto first = s.find('\n') + 1;
         const auto second = s.find('\n', first) + 1;
         return s.substr(0, first) + s.substr(second);  // trial 1 removed: trial 2 comes first
       })});
  c.push_back(
      {"resume_log_not_a_log", resume, "log.jsonl", 1,
       map_and_log("log.jsonl", [](const std::string&) { return std::string("{\"a\": 1}\n{\"b\": 2}\n"); })});
  c.push_back({"resume_other_algorithm", with(resume_base, {"--algo", "ite", "--trials", "5"}),
               "belongs to another run", 1, map_and_log("log.jsonl", keep)});
  c.push_back({"resume_other_seed", with(resume, {"--seed", "7"}), "seed 0 in the log, 7 for this run", 1,
               map_and_log("log.jsonl", keep)});
  c.push_back({"resume_other_config", with(resume_base, {"--algo", "site", "--trials", "9"}),
               "config differs (adapt.stopping.max_trials)", 1, map_and_log("log.jsonl", keep)});
  c.push_back(
      {"resume_other_map", resume, "belongs to another run", 1, [](const fs::path& dir, const fs::path& fx) {
         copy_in(fx, dir, "map.h5");
         std::string log = slurp(fx / "partial.jsonl");
         const std::string key = "\"map_hash\":\"";
         const auto at = log.find(key) + key.size();
         log.replace(at, 16, "0123456789abcdef");
         spit(dir / "log.jsonl", log);
       }});
  c.push_back(
      {"resume_finished_log", resume, "the run is finished", 1, [](const fs::path& dir, const fs::path& fx) {
         copy_in(fx, dir, "map.h5");
         copy_in(fx, dir, "full.jsonl", "log.jsonl");
       }});
  c.push_back({"resume_without_log",
               {"adapt", "--map", "map.h5", "--damage", "locked_hip", "--resume"},
               "--log LOG.jsonl is required",
               1,
               map_and_log("log.jsonl", keep)});
  // ---- adapt --robot-mode bridge: faulty bridges (the log, if created, holds only its header)
  auto bridge_case = [&](const std::string& name, const std::string& script, const std::string& expect) {
    c.push_back({name,
                 {"adapt", "--map", "map.h5", "--robot-mode", "bridge", "--robot-cmd", "sh b.sh", "--trials",
                  "3", "--log", "b.jsonl", "--timeout", "1", "--quiet"},
                 expect,
                 1,
                 map_and("b.sh", script),
                 {"b.jsonl"}});
  };
  bridge_case("bridge_garbage", "read l; echo garbage; cat > /dev/null\n", "answer is not JSON");
  bridge_case("bridge_never_answers", "sleep 30\n", "no answer within 1 s");
  bridge_case("bridge_dies", "exit 3\n", "exited");
  bridge_case("bridge_wrong_safety_count", bridge("{\"speed\": 0.1, \"safety\": [1, 2], \"ok\": true}"),
              "\"safety\" has 2 values, expected 1");
  bridge_case("bridge_missing_speed", bridge("{\"safety\": [1], \"ok\": true}"), "speed");
  bridge_case("bridge_wrong_trial", bridge("{\"trial\": 99, \"speed\": 0.1, \"safety\": [1], \"ok\": true}"),
              "answer is for trial 99, expected 1 (bridge out of step): '{\"trial\": 99, \"speed\": 0.1");
  bridge_case("bridge_trial_beyond_64_bits",
              bridge("{\"trial\": 99999999999999999999, \"speed\": 0.1, \"safety\": [1], \"ok\": true}"),
              "answer is for trial 1e+20, expected 1 (bridge out of step)");
  bridge_case("bridge_bad_protocol",
              "echo '{\"hello\": \"x\", \"protocol\": 99}'\n" +
                  bridge("{\"speed\": 1, \"safety\": [1], \"ok\": true}"),
              "protocol 99");
  c.push_back({"bridge_tcp_refused",
               {"adapt", "--map", "map.h5", "--robot-mode", "bridge", "--robot-cmd", "tcp://127.0.0.1:1",
                "--log", "b.jsonl", "--timeout", "1"},
               "cannot connect",
               1,
               map_and("", ""),
               {"b.jsonl"}});
  c.push_back({"bridge_tcp_bad_endpoint",
               {"adapt", "--map", "map.h5", "--robot-mode", "bridge", "--robot-cmd", "tcp://nohost", "--log",
                "b.jsonl"},
               "tcp://HOST:PORT",
               1,
               map_and("", ""),
               {"b.jsonl"}});
  c.push_back(
      {"bridge_tcp_port_beyond_int",
       {"adapt", "--map", "map.h5", "--robot-mode", "bridge", "--robot-cmd", "tcp://127.0.0.1:99999999999",
        "--log", "b.jsonl"},
       "bridge endpoint 'tcp://127.0.0.1:99999999999': PORT (tcp://HOST:PORT): expected 1..65535, got "
       "99999999999",
       1,
       map_and("", ""),
       {"b.jsonl"}});
  c.push_back({"manual_end_of_input",
               {"adapt", "--map", "map.h5", "--robot-mode", "manual", "--trials", "2", "--log", "b.jsonl"},
               "end of input while asking for speed",
               1,
               map_and("", ""),
               {"b.jsonl"}});
  c.push_back({"adapt_seed_negative", with(adapt, {"--seed", "-1"}), "--seed", 2, map_and("", "")});
  c.push_back({"eval_seed_negative",
               {"eval", "--random", "--seed", "-5"},
               "--seed: expected 0..18446744073709551615, got -5",
               2});
  c.push_back({"eval_threads_negative",
               {"eval", "--reference", "--threads", "-1"},
               "--threads: expected 0..1024, got -1",
               2});
  c.push_back({"bridge_no_command",
               {"adapt", "--map", "map.h5", "--robot-mode", "bridge", "--log", "b.jsonl"},
               "needs --robot-cmd",
               1,
               map_and("", "")});
  // ---- experiment: a map at maps.paths must be the map the experiment would build (the fixture's
  // map.h5: the tiny config, seed 3, 300 evaluations, 1 s episodes); refused before anything is written.
  const std::vector<std::string> experiment = {"experiment", "--config",    "exp.yaml", "--out",
                                               "out",        "--no-report", "--quiet"};
  const auto experiment_on_map = [](const std::string& maps_extra, const std::string& map_config) {
    return [maps_extra, map_config](const fs::path& dir, const fs::path& fx) {
      copy_in(fx, dir, "map.h5");
      spit(dir / "m.yaml", map_config);
      spit(dir / "exp.yaml", "maps:\n  config: m.yaml\n  seeds: [3]\n  paths: [map.h5]\n" + maps_extra +
                                 "damages: [locked_hip]\nalgorithms: [site]\nreplicates: 1\ntrials: 2\n");
    };
  };
  c.push_back({"experiment_map_other_episode_length", experiment,
               "was built with another map config than map 1's (episode_duration: 1 vs 2", 1,
               experiment_on_map("  episode_duration: 2.0\n", tiny_map_config())});
  c.push_back({"experiment_gap_unknown", experiment, "exp.yaml: gaps[1]: unknown gap profile 'gap-extreme'",
               1, [&](const fs::path& dir, const fs::path& fx) {
                 experiment_on_map("", tiny_map_config())(dir, fx);
                 spit(dir / "exp.yaml", slurp(dir / "exp.yaml") + "gaps: [gap-easy, gap-extreme]\n");
               }});
  c.push_back({"experiment_gap_file", experiment, "exp.yaml: gaps[0]: must be a built-in gap profile name", 1,
               [&](const fs::path& dir, const fs::path& fx) {
                 experiment_on_map("", tiny_map_config())(dir, fx);
                 spit(dir / "g.yaml", "name: g\nfriction: {scale: 0.9}\n");
                 spit(dir / "exp.yaml", slurp(dir / "exp.yaml") + "gaps: [./g.yaml]\n");
               }});
  c.push_back({"experiment_map_other_budget", experiment, "(evaluations: 300 vs 200", 1,
               experiment_on_map("  evaluations: 200\n", tiny_map_config())});
  c.push_back({"experiment_map_other_grid", experiment, "(archive (grid, measures or replacement rule)", 1,
               experiment_on_map("", edited_config("bins: 4", "bins: 5"))});
  c.push_back({"experiment_map_other_seed", experiment, "was built with seed 3, not map 1's seed 4", 1,
               [&](const fs::path& dir, const fs::path& fx) {
                 experiment_on_map("", tiny_map_config(4))(dir, fx);
                 spit(dir / "exp.yaml", replace_all(slurp(dir / "exp.yaml"), "seeds: [3]", "seeds: [4]"));
               }});
  c.push_back({"experiment_map_other_robot", experiment, "the map was built for another robot model", 1,
               [&](const fs::path& dir, const fs::path& fx) {
                 spit(dir / "r.yaml", robot_copy("# a different robot file\n"));
                 experiment_on_map("", tiny_map_config(3, 300, (dir / "r.yaml").string()))(dir, fx);
                 // The copy keeps no damage files: the intact robot.
                 spit(dir / "exp.yaml", replace_all(slurp(dir / "exp.yaml"), "[locked_hip]", "[intact]"));
               }});
  // numbers of an experiment config (the map config is the fixture's)
  const auto experiment_edited = [&](const std::string& from, const std::string& to) {
    return [=](const fs::path& dir, const fs::path& fx) {
      experiment_on_map("", tiny_map_config())(dir, fx);
      spit(dir / "exp.yaml", replace_all(slurp(dir / "exp.yaml"), from, to));
    };
  };
  c.push_back({"experiment_seed_wraps_around", experiment,
               "exp.yaml: seed: expected 0..18446744073709551614 (the last run's seed is seed + 1), got "
               "18446744073709551615",
               1, experiment_edited("replicates: 1", "replicates: 2\nseed: 18446744073709551615")});
  c.push_back(
      {"experiment_site_multi_without_profiles", experiment,
       "exp.yaml: algorithms[1]: site-multi weighs several maps per run: list the profiles to build them "
       "under in maps.gap_profiles",
       1, experiment_edited("algorithms: [site]", "algorithms: [site, site-multi]")});
  c.push_back({"experiment_oracle_without_gaps", experiment,
               "exp.yaml: oracle: needs gaps: (an oracle run adapts on the map of its run's gap)", 1,
               experiment_edited("algorithms: [site]", "algorithms: [site]\noracle: [site]")});
  c.push_back({"experiment_oracle_gap_without_map", experiment,
               "exp.yaml: gaps[1]: has no map for oracle runs: add gap-hard to maps.gap_profiles", 1,
               experiment_edited("algorithms: [site]",
                                 "algorithms: [site]\noracle: [site]\n"
                                 "gaps: [nominal, gap-hard]")});
  c.push_back({"experiment_gap_profiles_nominal", experiment,
               "exp.yaml: maps.gap_profiles[0]: the nominal map is always there", 1,
               experiment_edited("paths: [map.h5]", "paths: [map.h5]\n  gap_profiles: [nominal]")});
  c.push_back({"adapt_extra_map_for_site",
               {"adapt", "--map", "map.h5", "--extra-map", "map.h5", "--algo", "site", "--damage", "intact",
                "--log", "l.jsonl"},
               "adaptation: site adapts on one map; 2 maps were given",
               1,
               [](const fs::path& dir, const fs::path& fx) { copy_in(fx, dir, "map.h5"); }});
  c.push_back({"experiment_trials_huge", experiment, "exp.yaml: trials: expected 1..1000, got 1e9", 1,
               experiment_edited("trials: 2", "trials: 1e9")});
  c.push_back({"experiment_replicates_huge", experiment, "exp.yaml: replicates: expected 1..1000, got 1e6", 1,
               experiment_edited("replicates: 1", "replicates: 1e6")});
  c.push_back({"experiment_map_seed_beyond_64_bits", experiment,
               "exp.yaml: maps.seeds[0]: expected 0..18446744073709551615, got 99999999999999999999", 1,
               experiment_edited("seeds: [3]", "seeds: [99999999999999999999]")});
  c.push_back({"experiment_maps_evaluations_huge", experiment,
               "exp.yaml: maps.evaluations: expected 1..1000000000, got 1e12", 1,
               experiment_on_map("  evaluations: 1e12\n", tiny_map_config())});
  // ---- dashboard (the HTTP layer's bad requests, traversal and changing logs: tests/dashboard)
  c.push_back({"dashboard_no_input", {"dashboard"}, "give --log LOG.jsonl or --experiment DIR"});
  c.push_back({"dashboard_log_and_experiment",
               {"dashboard", "--log", "a.jsonl", "--experiment", "."},
               "excludes",
               2});
  c.push_back({"dashboard_remote_host",
               {"dashboard", "--log", "a.jsonl", "--host", "0.0.0.0", "--port", "0"},
               "not a loopback address",
               1});
  c.push_back(
      {"dashboard_port_out_of_range", {"dashboard", "--log", "a.jsonl", "--port", "70000"}, "--port", 2});
  c.push_back({"dashboard_experiment_missing", {"dashboard", "--experiment", "nosuch"}, "nosuch", 2});
  c.push_back(
      {"dashboard_map_missing", {"dashboard", "--log", "a.jsonl", "--map", "missing.h5"}, "missing.h5", 2});
  c.push_back({"dashboard_map_not_a_map",
               {"dashboard", "--log", "a.jsonl", "--map", "bogus.h5", "--port", "0"},
               "bogus.h5",
               1,
               write("bogus.h5", "not an HDF5 file\n")});
  for (Case& n : number_cases()) c.push_back(std::move(n));
  for (Case& n : gap_cases()) c.push_back(std::move(n));
  for (Case& n : robot_init_cases()) c.push_back(std::move(n));
  for (Case& n : physics_cases()) c.push_back(std::move(n));
  return c;
}

// Readable names in failure messages instead of the bytes of the struct.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, IsRejectedCleanly) {
  const Case& tc = GetParam();
  if (!tc.known_bug.empty()) GTEST_SKIP() << "known bug: " << tc.known_bug;
  const fs::path fixture = fixture_dir();
  const fs::path root = fresh_dir(tc.name);
  const fs::path dir = root / "cwd";
  fs::create_directories(dir);
  if (tc.setup) tc.setup(dir, fixture);
  const auto before = snapshot(dir);

  const RunResult r = run_safeite(dir, tc.args, root, 30.0);

  EXPECT_FALSE(r.timed_out) << "safe-ite hung";
  EXPECT_EQ(r.signal, 0) << "safe-ite was killed by signal " << r.signal << "\nstderr: " << r.err;
  EXPECT_EQ(r.exit_code, tc.exit_code) << "stderr: " << r.err;
  EXPECT_NE(r.err.find(tc.expect), std::string::npos)
      << "stderr does not name the problem ('" << tc.expect << "'):\n"
      << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  if (tc.exit_code == 1) {
    EXPECT_NE(r.err.find("safe-ite: error: "), std::string::npos) << r.err;
  }

  const auto after = snapshot(dir);
  for (const auto& [name, bytes] : before) {
    const auto it = after.find(name);
    ASSERT_NE(it, after.end()) << name << " was deleted";
    EXPECT_TRUE(it->second == bytes) << name << " was modified";
  }
  for (const auto& [name, bytes] : after) {
    if (before.count(name)) continue;
    const bool allowed =
        std::find(tc.header_only_logs.begin(), tc.header_only_logs.end(), name) != tc.header_only_logs.end();
    EXPECT_TRUE(allowed) << "a new file was left behind: " << name << " (" << bytes.size() << " bytes)";
    if (allowed) {
      const auto log = safeite::ite::read_trial_log((dir / name).string());
      EXPECT_TRUE(log.trials.empty()) << name << " records trials although none ran";
      EXPECT_FALSE(log.summary.has_value());
      EXPECT_FALSE(log.truncated_last_line);
    }
  }
  if (!HasFailure()) fs::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(BadInputCatalogue, HasAtLeastThirtyDistinctCases) {
  const auto cases = catalogue();
  EXPECT_GE(cases.size(), 30u);
  std::set<std::string> names;
  for (const auto& c : cases) EXPECT_TRUE(names.insert(c.name).second) << "duplicate case " << c.name;
}

}  // namespace

// A bridge whose answers are well-formed but whose values are unusable (near or beyond the double
// limit, NaN, a number as a string, more digits than a double holds): each such trial is a failed
// trial whose message keeps the raw answer, the trials measured before and after are kept, and the
// run goes on to its budget (docs/robot-bridge.md, "Unusable values").
TEST(BridgeValues, UnusableAnswersAreFailedTrialsAndTheRunGoesOn) {
  const std::string digits400(400, '9');
  const std::vector<std::string> answers = {
      R"({"speed": 0.1, "safety": [1.0], "ok": true})",
      R"({"speed": 1e308, "safety": [1.0], "ok": true})",
      R"({"speed": NaN, "safety": [1.0], "ok": true})",
      R"({"speed": "NaN", "safety": [1.0], "ok": true})",
      R"({"speed": 0.1, "safety": [-1e308], "ok": true})",
      R"({"speed": 1e999, "safety": [1.0], "ok": true})",
      R"({"speed": )" + digits400 + R"(, "safety": [1.0], "ok": true})",
      R"({"speed": 0.2, "safety": [1.0], "ok": true})",
  };
  std::string script = "n=0\nwhile read l; do\n  n=$((n+1))\n  case $n in\n";
  for (std::size_t i = 0; i < answers.size(); ++i)
    script += "    " + std::to_string(i + 1) + ") echo '" + answers[i] + "' ;;\n";
  script += "  esac\ndone\n";
  const fs::path root = fresh_dir("bridge_values");
  const fs::path dir = root / "cwd";
  fs::create_directories(dir);
  fs::copy_file(fixture_dir() / "map.h5", dir / "map.h5");
  spit(dir / "b.sh", script);

  const RunResult r =
      run_safeite(dir,
                  {"adapt", "--map", "map.h5", "--robot-mode", "bridge", "--robot-cmd", "sh b.sh", "--trials",
                   std::to_string(answers.size()), "--log", "b.jsonl", "--timeout", "10", "--quiet"},
                  root, 60.0);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  const auto log = safeite::ite::read_trial_log((dir / "b.jsonl").string());
  ASSERT_EQ(log.trials.size(), answers.size());
  EXPECT_TRUE(log.summary.has_value());
  EXPECT_TRUE(log.trials.front().ok);
  EXPECT_DOUBLE_EQ(log.trials.front().speed, 0.1);
  EXPECT_TRUE(log.trials.back().ok);
  EXPECT_DOUBLE_EQ(log.trials.back().speed, 0.2);
  const std::vector<std::string> problems = {
      R"("speed" is 1e+308, outside [-100, 100] m/s)",
      R"("speed" is 'NaN', not a finite number)",
      R"("speed" must be a number, got the string 'NaN')",
      R"("safety"[0] is -1e+308, outside [-1000000000, 1000000000])",
      R"("speed" is '1e999', beyond the range of a double)",
      R"(beyond the range of a double)",
  };
  for (std::size_t i = 1; i + 1 < answers.size(); ++i) {
    const auto& t = log.trials[i];
    EXPECT_FALSE(t.ok) << "trial " << t.trial;
    EXPECT_EQ(t.message.rfind("answer refused (", 0), 0u) << t.message;
    EXPECT_NE(t.message.find(problems[i - 1]), std::string::npos) << t.message;
    EXPECT_NE(t.message.find(answers[i]), std::string::npos) << "the raw answer is kept: " << t.message;
  }
  if (!HasFailure()) fs::remove_all(root);
}
