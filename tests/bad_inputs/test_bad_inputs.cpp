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

std::vector<Case> catalogue() {
  const std::string p37 = params(37, "0.5");
  std::vector<Case> c;
  // ---- top level and eval
  c.push_back({"unknown_subcommand", {"bogus"}, "unknown command 'bogus' for 'safe-ite' (commands: ", 2});
  c.push_back({"unknown_map_subcommand", {"map", "bogus"}, "unknown command 'bogus' for 'safe-ite map'", 2});
  c.push_back({"bad_log_level", {"--log-level", "loud", "eval", "--reference"}, "unknown log level 'loud'"});
  c.push_back({"eval_no_mode", {"eval"}, "exactly one of --params, --random, --reference"});
  c.push_back({"eval_params_wrong_count", {"eval", "--params", "0.5,0.5"}, "expected 37 values"});
  c.push_back(
      {"eval_params_above_one", {"eval", "--params", params(37, "1.5")}, "expected a value in [0, 1]"});
  c.push_back({"eval_params_negative",
               {"eval", "--params", params(37, "0.5", "-0.1")},
               "expected a value in [0, 1]"});
  c.push_back({"eval_params_nan", {"eval", "--params", params(37, "nan")}, "is nan"});
  c.push_back({"eval_params_not_a_number",
               {"eval", "--params", params(37, "0.5", "abc")},
               "('abc') is not a number"});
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
  c.push_back({"eval_duration_negative", {"eval", "--reference", "--duration", "-1"}, "--duration"});
  c.push_back({"eval_count_zero", {"eval", "--random", "--count", "0"}, "--count: expected >= 1"});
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
  c.push_back({"map_config_bins_wrong_type", build, "bins: expected an integer", 1,
               write("c.yaml", edited_config("bins: 4", "bins: four"))});
  c.push_back(
      {"map_config_bins_zero", build, "bins >= 1", 1, write("c.yaml", edited_config("bins: 4", "bins: 0"))});
  c.push_back({"map_config_bounds_reversed", build, "expected lower < upper", 1,
               write("c.yaml", edited_config("lower: 0.0, upper: 1.0", "lower: 1.0, upper: 0.0"))});
  c.push_back({"map_config_nan_sigma", build, "sigma: expected a finite number", 1,
               write("c.yaml", edited_config("sigma: 0.1", "sigma: .nan"))});
  c.push_back({"map_config_unknown_operator", build, "'crossover'", 1,
               write("c.yaml", edited_config("operator: gaussian", "operator: crossover"))});
  c.push_back({"map_config_percentile_out_of_range", build, "percentile: must be in [0, 100]", 1,
               write("c.yaml", edited_config("percentile: 50", "percentile: 150"))});
  c.push_back({"map_config_threshold_measure", build, "must be one of archive.measures", 1,
               write("c.yaml", edited_config("measure: safety,", "measure: peak_force,"))});
  c.push_back({"map_config_missing_robot", build, "nowhere.yaml", 1,
               write("c.yaml",
                     edited_config("robot: " + kSrc + "/configs/icub_crawler.yaml", "robot: nowhere.yaml"))});
  c.push_back({"map_config_negative_evaluations", build, "evaluations", 1,
               write("c.yaml", edited_config("evaluations: 300", "evaluations: -3"))});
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
  c.push_back({"map_out_dir_missing",
               {"map", "build", "--config", "c.yaml", "--out", "nodir/new.h5", "--quiet"},
               "nodir/",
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
               "--top",
               1,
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
               "thresholds: expected a list of numbers (a finite number), got [nan]", 1, map_and("", "")});
  c.push_back({"adapt_trials_zero", with(adapt, {"--trials", "0"}),
               "--trials: expected a number > 0, got '0'", 2, map_and("", "")});
  c.push_back({"adapt_delta_out_of_range", with(adapt, {"--algo", "site-delta", "--delta", "2"}),
               "--delta: expected a number in [0, 1], got '2'", 2, map_and("", "")});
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
  c.push_back({"adapt_config_wrong_type", with(adapt, {"--config", "a.yaml"}),
               "length_scale: expected a number", 1, map_and("a.yaml", "adapt: {length_scale: big}\n")});
  c.push_back({"adapt_config_negative_noise", with(adapt, {"--config", "a.yaml"}),
               "adapt.noise: expected a number >= 0, got -1", 1, map_and("a.yaml", "adapt: {noise: -1}\n")});
  c.push_back({"adapt_config_zero_trials", with(adapt, {"--config", "a.yaml"}),
               "adapt.stopping.max_trials: expected 1..10000, got 0", 1,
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
  bridge_case("bridge_nan", bridge("{\"speed\": NaN, \"safety\": [1], \"ok\": true}"), "NaN");
  bridge_case("bridge_huge_number", bridge("{\"speed\": 1e999, \"safety\": [1], \"ok\": true}"),
              "out of range");
  bridge_case("bridge_missing_speed", bridge("{\"safety\": [1], \"ok\": true}"), "speed");
  bridge_case("bridge_wrong_trial", bridge("{\"trial\": 99, \"speed\": 0.1, \"safety\": [1], \"ok\": true}"),
              "99");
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
  c.push_back({"manual_end_of_input",
               {"adapt", "--map", "map.h5", "--robot-mode", "manual", "--trials", "2", "--log", "b.jsonl"},
               "end of input while asking for speed",
               1,
               map_and("", ""),
               {"b.jsonl"}});
  c.push_back({"adapt_seed_negative", with(adapt, {"--seed", "-1"}), "--seed", 2, map_and("", "")});
  c.push_back({"eval_seed_negative", {"eval", "--random", "--seed", "-5"}, "non-negative integer", 2});
  c.push_back({"eval_threads_negative",
               {"eval", "--reference", "--threads", "-1"},
               "--threads: expected a number >= 0",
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
