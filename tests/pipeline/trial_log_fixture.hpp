#pragma once
// A small trial log written for a test: one line per trial with its speed, whether it ran and was
// safe, and one value for all its controller parameters.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/ite/trial_log.hpp"

namespace safeite::pipeline::testing {

struct FixtureTrial {
  double speed;
  bool ok, safe;
  double param;  // every controller parameter of the trial
};

// Writes SAFEITE_BINARY_DIR/test_pipeline/logs/<name> (replacing it) with `config` as the header's
// recorded config; returns its path.
inline std::string write_fixture_log(const std::string& name, const nlohmann::json& config,
                                     const std::vector<FixtureTrial>& trials, std::size_t num_params) {
  const std::filesystem::path dir = std::filesystem::path(SAFEITE_BINARY_DIR) / "test_pipeline" / "logs";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  ite::TrialLogWriter w =
      ite::TrialLogWriter::create(path, ite::make_header("h", "site", config, 1), /*overwrite=*/true);
  int k = 0;
  for (const FixtureTrial& t : trials) {
    ite::TrialRecord r;
    r.trial = ++k;
    r.cell = 10 + k;
    r.params.assign(num_params, t.param);
    r.descriptor = {0.5};
    r.ok = t.ok;
    r.speed = t.speed;
    r.safety = {1.0};
    r.safe = t.ok && t.safe;
    w.append_trial(r);
  }
  return path;
}

}  // namespace safeite::pipeline::testing
