#include "safeite/pipeline/experiment_shards.hpp"

#include <charconv>
#include <filesystem>
#include <map>
#include <set>

#include "safeite/core/error.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/trial_record.hpp"
#include "safeite/pipeline/experiment_results.hpp"

namespace safeite::pipeline {

namespace {

namespace fs = std::filesystem;

constexpr const char* kShardFormat = "safe-ite-shard";
constexpr int kShardVersion = 1;

bool parse_int(const std::string& s, int& value) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

// [damage, algorithm, map, replicate], and the gap last when the experiment has `gaps:`.
nlohmann::json run_key(const RunSpec& r) {
  nlohmann::json key = {r.damage, r.algorithm, r.map, r.replicate};
  if (!r.gap.empty()) key.push_back(r.gap);
  return key;
}

nlohmann::json run_keys(const std::vector<RunSpec>& runs) {
  nlohmann::json keys = nlohmann::json::array();
  for (const auto& r : runs) keys.push_back(run_key(r));
  return keys;
}

// The experiment without what may differ between machines: its file, the maps' paths and the map
// config's path (the map configs themselves are compared per map).
std::string comparable_yaml(ExperimentConfig c) {
  c.file = "-";  // resolved_yaml makes paths absolute: a placeholder, not an empty path
  c.map_paths.assign(c.map_seeds.size(), "-");
  c.map_config = "-";
  return to_yaml(c, "-");
}

void check_same_experiment(const ExperimentConfig& a, const ExperimentConfig& b, const std::string& where) {
  if (comparable_yaml(a) != comparable_yaml(b)) {
    throw ConfigError(where + ": another experiment than " + a.file +
                      " (its experiment.yaml differs in more than paths): shards of one experiment only");
  }
  for (int k = 1; k <= static_cast<int>(a.map_seeds.size()); ++k) {
    const std::string diff =
        map_config_difference(map_build_config(a, k, 0), map_build_config(b, k, 0), true);
    if (!diff.empty())
      throw ConfigError(where + ": map " + std::to_string(k) + " has another config (" + diff + ")");
  }
}

// Copies `from` to `to` unless `to` holds it already; the same file with other contents is refused.
void merge_file(const std::string& from, const std::string& to, const std::string& what) {
  const std::string text = io::read_file(from);
  if (io::file_exists(to)) {
    if (io::read_file(to) != text) {
      throw StateError(what + ": " + from + " differs from " + to +
                       " (the same run or shard finished twice with different results; keep one)");
    }
    return;
  }
  io::make_directories(io::parent_directory(to));
  io::atomic_write_file(to, text);
}

// The shard records of `dir`, by (index, count), read and checked for their format.
std::map<std::pair<int, int>, nlohmann::json> read_shard_records(const std::string& dir) {
  std::map<std::pair<int, int>, nlohmann::json> out;
  const std::string shards = ExperimentLayout(dir).shards_dir();
  if (!fs::is_directory(shards)) return out;
  for (const auto& entry : fs::directory_iterator(shards)) {
    const auto name = ExperimentLayout::parse_shard_record_name(entry.path().filename().string());
    if (!name) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(io::read_file(entry.path().string()));
    } catch (const nlohmann::json::exception& e) {
      throw IoError(entry.path().string() + ": not a shard record (" + e.what() + ")");
    }
    if (!j.is_object() || j.value("format", "") != kShardFormat || j.value("shard", 0) != name->index ||
        j.value("shards", 0) != name->count || !j.contains("runs")) {
      throw IoError(entry.path().string() + ": not a shard record of safe-ite (format " + kShardFormat + " " +
                    std::to_string(kShardVersion) + ", its name's shard and count)");
    }
    out.emplace(std::make_pair(name->index, name->count), std::move(j));
  }
  return out;
}

std::string shard_list(const std::vector<int>& shards, int count) {
  std::string s;
  for (int i : shards) s += (s.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(count);
  return s;
}

// The one shard count of `records`, every shard of it present, each with the plan's runs.
int check_shards(const std::map<std::pair<int, int>, nlohmann::json>& records,
                 const std::vector<RunSpec>& plan, const std::string& dir) {
  if (records.empty()) {
    throw StateError(ExperimentLayout(dir).shards_dir() +
                     ": no shard record (run `safe-ite experiment --shard I/N` for every I first)");
  }
  std::set<int> counts;
  for (const auto& [key, j] : records) counts.insert(key.second);
  if (counts.size() > 1) {
    std::string list;
    for (int n : counts) list += (list.empty() ? "" : ", ") + std::to_string(n);
    throw StateError(dir + ": shard records of different shard counts (" + list +
                     "): one experiment is split one way; remove the others' records");
  }
  const int n = *counts.begin();
  std::vector<int> missing;
  for (int i = 1; i <= n; ++i) {
    const auto it = records.find({i, n});
    if (it == records.end()) {
      missing.push_back(i);
      continue;
    }
    if (it->second["runs"] != run_keys(select_shard(plan, Shard{i, n}))) {
      throw StateError(dir + ": shard " + std::to_string(i) + "/" + std::to_string(n) +
                       " ran other runs than this experiment's plan gives it (a changed config?)");
    }
  }
  if (!missing.empty()) {
    throw StateError(dir + ": missing shard" + (missing.size() > 1 ? "s " : " ") + shard_list(missing, n) +
                     " (run them with --shard I/" + std::to_string(n) +
                     "; a requeued shard continues where it stopped); nothing merged");
  }
  std::set<std::string> fingerprints;
  for (const auto& [key, j] : records) fingerprints.insert(j["software"].value("defaults_fingerprint", "?"));
  if (fingerprints.size() > 1) {
    throw StateError(dir + ": the shards ran with different algorithm defaults (defaults_fingerprint " +
                     *fingerprints.begin() + ", " + *fingerprints.rbegin() + "): rerun them with one binary");
  }
  return n;
}

nlohmann::json merged_timing(const std::map<std::pair<int, int>, nlohmann::json>& records) {
  const nlohmann::json& first = records.begin()->second;
  nlohmann::json t = {{"merged", true}, {"shards", nlohmann::json::array()}};
  double wall = 0, cpu = 0;
  std::size_t run = 0, skipped = 0, resumed = 0, revalidated = 0;
  for (const auto& [key, j] : records) {
    wall += j.value("adaptation_time_s", 0.0);
    cpu += j.value("adaptation_cpu_s", 0.0);
    run += j.value("runs_run", std::size_t{0});
    skipped += j.value("runs_skipped", std::size_t{0});
    resumed += j.value("runs_resumed", std::size_t{0});
    revalidated += j.value("runs_revalidated", std::size_t{0});
    t["shards"].push_back({{"shard", key.first},
                           {"runs", j["runs"].size()},
                           {"runs_run", j.value("runs_run", 0)},
                           {"adaptation_time_s", j.value("adaptation_time_s", 0.0)},
                           {"machine", j.value("machine", nlohmann::json())},
                           {"finished", j.value("finished", "")}});
  }
  // The shards' summed wall times: the work, not the elapsed time (they may have run side by side).
  t["adaptation_time_s"] = wall;
  t["adaptation_cpu_s"] = cpu;
  t["runs_run"] = run;
  t["runs_skipped"] = skipped;
  t["runs_resumed"] = resumed;
  t["runs_revalidated"] = revalidated;
  for (const char* k : {"machine", "threads", "software", "maps", "map_time_s", "map_cpu_s"}) {
    if (first.contains(k)) t[k] = first[k];
  }
  t["finished"] = ite::utc_timestamp();
  return t;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), s.index) ||
      !parse_int(text.substr(slash + 1), s.count)) {
    throw InvalidArgument("--shard '" + text + "': expected I/N, e.g. 3/8 (shard 3 of 8)");
  }
  if (s.count < 1 || s.count > kMaxShards) {
    throw InvalidArgument("--shard '" + text + "': N must be between 1 and " + std::to_string(kMaxShards));
  }
  if (s.index < 1 || s.index > s.count) {
    throw InvalidArgument("--shard '" + text + "': I must be between 1 and N (" + std::to_string(s.count) +
                          ")");
  }
  return s;
}

std::vector<RunSpec> select_shard(const std::vector<RunSpec>& runs, Shard s) {
  if (!s.active()) return runs;
  std::vector<RunSpec> out;
  for (std::size_t i = static_cast<std::size_t>(s.index - 1); i < runs.size();
       i += static_cast<std::size_t>(s.count))
    out.push_back(runs[i]);
  return out;
}

void write_shard_record(const std::string& out, Shard s, const std::vector<RunSpec>& runs,
                        const nlohmann::json& result) {
  nlohmann::json j = result;
  j["format"] = kShardFormat;
  j["version"] = kShardVersion;
  j["shard"] = s.index;
  j["shards"] = s.count;
  j["runs"] = run_keys(runs);
  const ExperimentLayout layout(out);
  io::make_directories(layout.shards_dir());
  io::atomic_write_file(layout.shard_record(s.index, s.count), j.dump(1) + "\n");
}

nlohmann::json merge_experiment(const std::string& dir, const std::vector<std::string>& more) {
  const ExperimentLayout layout(dir);
  if (!io::file_exists(layout.resolved_config())) {
    throw IoError(dir + ": no experiment.yaml (is it the --out folder of a sharded `safe-ite experiment`?)");
  }
  const ExperimentConfig config = load_experiment_config(layout.resolved_config());
  const std::vector<RunSpec> plan = plan_runs(config, dir);
  for (const std::string& m : more) {
    const ExperimentLayout other(m);
    if (!io::file_exists(other.resolved_config()))
      throw IoError(m + ": no experiment.yaml (not a shard's folder)");
    check_same_experiment(config, load_experiment_config(other.resolved_config()), m);
    for (const RunSpec& r : plan) {
      const std::string from = other.run_log(r.condition(), r.algorithm, r.map, r.replicate);
      if (io::file_exists(from)) merge_file(from, r.log, "run " + run_key(r).dump());
    }
    for (const auto& [key, j] : read_shard_records(m)) {
      merge_file(other.shard_record(key.first, key.second), layout.shard_record(key.first, key.second),
                 "shard " + std::to_string(key.first) + "/" + std::to_string(key.second));
    }
  }
  const auto records = read_shard_records(dir);
  check_shards(records, plan, dir);
  write_results(plan, dir);  // StateError naming the first run that did not finish: no runs.csv then
  nlohmann::json timing = merged_timing(records);
  timing["runs"] = plan.size();
  io::atomic_write_file(layout.timing_json(), timing.dump(2) + "\n");
  return timing;
}

}  // namespace safeite::pipeline
