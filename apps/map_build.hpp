#pragma once
// Building a behavior-performance map of a simulated robot: the map config (YAML), the bridge
// between the simulator's evaluations and MAP-Elites, and the safety-threshold calibration.
// Used by `safe-ite map build` and by `safe-ite experiment`.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "safeite/qd/archive.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/evaluator.hpp"
#include "safeite/qd/map_elites.hpp"
#include "safeite/qd/run.hpp"
#include "safeite/sim/batch_evaluator.hpp"
#include "safeite/sim/evaluation_result.hpp"
#include "safeite/sim/robot.hpp"

namespace safeite::app {

// How the safety threshold of the adaptation is calibrated from the intact map:
// the `percentile`-th percentile of the elites' values of `measure`.
struct ThresholdRule {
  std::string measure = "safety";
  double percentile = 50.0;
};

struct MapBuildConfig {
  std::string file;            // the YAML file this came from
  std::string robot;           // robot YAML (resolved relative to `file`)
  std::uint64_t seed = 1;
  std::uint64_t evaluations = 100000;
  std::uint64_t checkpoint_every = 10000;
  std::uint64_t stats_every = 1000;
  int threads = 0;             // 0: every core
  double episode_duration = 0;  // s; 0: the robot file's value
  qd::ArchiveConfig archive;   // dimension names must be contact group names or "safety"
  qd::MapElitesConfig map_elites;
  ThresholdRule threshold;
  std::string yaml;            // the resolved config as YAML text (stored in the map)
};

// Parses and validates a map config; errors name the file and key.
MapBuildConfig load_map_build_config(const std::string& path);
// The resolved config as YAML (every field, defaults filled in).
std::string to_yaml(const MapBuildConfig& config);

// The value of a named measure of a simulator result: speed, safety, peak_force, mean_force,
// mean_torque, lateral_speed, or a contact group name. Throws InvalidArgument for unknown names.
double measure_of(const sim::EvaluationResult& result, const sim::Robot& robot, const std::string& name);
// Checks that every descriptor dimension and measure name is known for this robot.
void check_names(const MapBuildConfig& config, const sim::Robot& robot);
// A simulator result as a MAP-Elites evaluation (objective = speed; descriptor and measures by name).
qd::Evaluation to_evaluation(const sim::EvaluationResult& result, const sim::Robot& robot,
                             const qd::ArchiveConfig& archive);

// MAP-Elites' batch evaluator on top of the simulator's threaded batch evaluator.
class SimMapEvaluator : public qd::BatchEvaluator {
 public:
  SimMapEvaluator(const sim::Robot& robot, const qd::ArchiveConfig& archive, int threads, double duration);
  void evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                std::vector<qd::Evaluation>& results) override;

 private:
  const sim::Robot& robot_;
  const qd::ArchiveConfig& archive_;
  sim::BatchEvaluator batch_;
};

// The calibrated threshold (ThresholdRule) of an archive; throws InvalidArgument if it is empty.
double calibrate_threshold(const qd::Archive& archive, const ThresholdRule& rule);
struct MapBuildRequest {
  std::string out;         // output map; also the checkpoint
  bool resume = false;     // continue the checkpoint in `out`
  bool overwrite = false;  // replace an existing `out`
  bool quiet = false;      // no progress line
  bool use_mpi = true;     // under mpirun, spread the evaluations over the ranks (false: threads only)
  // For embedding (the Python module): false leaves SIGINT/SIGTERM alone, `should_stop` is polled at
  // every batch boundary instead (true: final checkpoint, then return with "interrupted": true), and
  // `on_progress` sees each batch.
  bool handle_signals = true;
  std::function<bool()> should_stop = {};
  std::function<void(const qd::RunProgress&, const qd::ArchiveStats&)> on_progress = {};
};

// Builds (or, with resume, continues) a map as `config` says; writes `out`, <stem>.config.yaml and
// <stem>.stats.jsonl. Under mpirun every rank calls it: rank 0 returns the summary (the keys of
// `safe-ite map build --json`), worker ranks {"mpi_worker": rank}. SIGINT/SIGTERM end it cleanly at a
// batch boundary with a final checkpoint ("interrupted": true).
nlohmann::json build_map(const MapBuildConfig& config, const MapBuildRequest& request);

// Metadata of a map built from `config` (config YAML, robot hash, seed, threshold keys).
qd::ArchiveMetadata map_metadata(const MapBuildConfig& config, const sim::Robot& robot);
// Adds safety_threshold, safety_threshold_measure and safety_threshold_percentile to `metadata`.
void store_threshold(qd::ArchiveMetadata& metadata, const qd::Archive& archive, const ThresholdRule& rule);

}  // namespace safeite::app
