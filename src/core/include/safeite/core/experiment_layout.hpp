#pragma once
// The experiment folder (docs/experiment.md, "The output folder"): every path below DIR, written
// once, for the runner, the results, the report, the videos and the dashboard.
//
//   DIR/experiment.yaml                               the resolved config (a --resume must match it)
//   DIR/maps/map<k>.h5                                the maps, unless maps.paths names them
//   DIR/logs/<damage>/<algorithm>/map<k>_rep<r>.jsonl every run's trial log
//   DIR/runs.csv, DIR/curves.csv                      one row per run, per trial of each run
//   DIR/timing.json                                   times, machine and software of the last session
//   DIR/summary.md, summary.json, fig_*.png           the report (scripts/report.py)
//   DIR/videos/index.md, index.json, <clips>          `safe-ite videos`
//   DIR/shards/shard-<I>-of-<N>.json                  a shard's record (`experiment --shard I/N`)
//
// Paths are DIR joined with "/" (relative stays relative; trailing slashes of DIR are dropped, so
// that "out/" and "out" give the same paths).

#include <optional>
#include <string>

namespace safeite {

class ExperimentLayout {
 public:
  explicit ExperimentLayout(std::string dir);

  const std::string& dir() const { return dir_; }
  std::string resolved_config() const { return in("experiment.yaml"); }
  std::string maps_dir() const { return in("maps"); }
  std::string map(int k) const;  // the default path of map k (1-based)
  std::string logs_dir() const { return in("logs"); }
  std::string algorithm_logs(const std::string& damage, const std::string& algorithm) const;
  std::string run_log(const std::string& damage, const std::string& algorithm, int map, int replicate) const;
  std::string runs_csv() const { return in("runs.csv"); }
  std::string curves_csv() const { return in("curves.csv"); }
  std::string timing_json() const { return in("timing.json"); }
  std::string summary_json() const { return in("summary.json"); }
  std::string summary_md() const { return in("summary.md"); }
  std::string videos_dir() const { return in("videos"); }
  std::string shards_dir() const { return in("shards"); }
  std::string shard_record(int index, int count) const;  // shard `index` (1-based) of `count`

  // "map<k>_rep<r>.jsonl", the file name of a run's log in its algorithm's folder.
  static std::string run_log_name(int map, int replicate);
  struct RunLogName {
    int map = 0;
    int replicate = 0;
  };
  // The map and replicate of a run's log file name; none for any other name (exactly the names
  // run_log_name writes: "map01_rep1.jsonl" or "map1_rep1.jsonl.bak" are not runs' logs).
  static std::optional<RunLogName> parse_run_log_name(const std::string& file_name);
  // "shard-<I>-of-<N>.json", and back (exactly that spelling, with 1 <= I <= N).
  static std::string shard_record_name(int index, int count);
  struct ShardRecordName {
    int index = 0;
    int count = 0;
  };
  static std::optional<ShardRecordName> parse_shard_record_name(const std::string& file_name);

 private:
  std::string in(const std::string& name) const { return (dir_ == "/" ? "" : dir_) + "/" + name; }
  std::string dir_;
};

}  // namespace safeite
