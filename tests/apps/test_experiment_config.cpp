// `safe-ite experiment` rejects bad configs before any work, naming the key; `safe-ite report`
// and a non-empty output folder fail with clear messages.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "experiment_test_util.hpp"

namespace safeite::test {
namespace {

namespace fs = std::filesystem;

// Writes `yaml` as a preset, runs the experiment on it and expects a failure whose message holds
// every one of `expected`. Nothing may have been written to the output folder but experiment.yaml
// (validation happens before the folder is touched).
void expect_rejected(const std::string& name, const std::string& yaml,
                     const std::vector<std::string>& expected) {
  const std::string dir = scratch_dir("config_" + name);
  write_text(dir + "/preset.yaml", yaml);
  const CommandResult r =
      run_safe_ite("experiment --config " + dir + "/preset.yaml --out " + dir + "/out --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  for (const auto& e : expected)
    EXPECT_NE(r.err.find(e), std::string::npos) << "missing '" << e << "' in: " << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out")) << "a rejected config must not create the output folder";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(ExperimentConfig, UnknownTopLevelKeyIsNamed) {
  expect_rejected("top_key", tiny_preset() + "replicats: 3\n", {"unknown key 'replicats'", "allowed:"});
}

TEST(ExperimentConfig, UnknownMapsKeyIsNamed) {
  expect_rejected("maps_key", replace(tiny_preset(), "  seeds: [7]\n", "  seeds: [7]\n  evals: 3\n"),
                  {"unknown key 'maps.evals'"});
}

TEST(ExperimentConfig, UnknownDamageIsNamedWithTheKnownOnes) {
  expect_rejected("damage",
                  replace(tiny_preset(), "[locked_shoulder, combined]", "[locked_shoulder, broken_leg]"),
                  {"damages[1]", "unknown damage 'broken_leg'", "locked_hip"});
}

TEST(ExperimentConfig, UnknownAlgorithmIsNamed) {
  expect_rejected("algorithm", replace(tiny_preset(), "[ite, moite, site, site-delta]", "[ite, sitee]"),
                  {"algorithms[1]", "unknown algorithm 'sitee'"});
}

TEST(ExperimentConfig, UnknownAdaptKeyIsNamed) {
  expect_rejected("adapt_key", replace(tiny_preset(), "length_scale: 0.1", "lengthscale: 0.1"),
                  {"adapt.lengthscale"});
}

TEST(ExperimentConfig, AlgorithmInsideAdaptIsRefused) {
  expect_rejected("adapt_algo", replace(tiny_preset(), "length_scale: 0.1", "algorithm: ite"),
                  {"adapt.algorithm", "algorithms"});
}

TEST(ExperimentConfig, BadNumbersAreNamed) {
  expect_rejected("replicates", replace(tiny_preset(), "replicates: 2", "replicates: 0"),
                  {"replicates: expected 1..1000, got 0"});
  expect_rejected("trials", replace(tiny_preset(), "trials: 5", "trials: many"),
                  {"trials: expected 1..1000, got 'many'"});
}

TEST(ExperimentConfig, PathsMustMatchTheMaps) {
  expect_rejected("paths", tiny_preset("a.h5, b.h5"), {"maps.paths", "one path per map"});
}

TEST(ExperimentConfig, MissingMapConfigIsNamed) {
  expect_rejected("map_config",
                  replace(tiny_preset(), "/configs/map_icub_crawler.yaml", "/configs/nope.yaml"),
                  {"maps.config", "nope.yaml"});
}

// Every shipped preset (experiments/, with its sensitivity runs) and every map config (configs/map_*.yaml,
// also those no preset names) passes validation: a dry run parses the map config too, emitters included.
TEST(ExperimentConfig, EveryShippedPresetAndMapConfigIsValid) {
  const std::string dir = scratch_dir("every_config");
  const fs::path source(SAFEITE_SOURCE_DIR);
  std::vector<fs::path> presets;
  for (const auto& e : fs::recursive_directory_iterator(source / "experiments"))
    if (e.path().extension() == ".yaml") presets.push_back(e.path());
  for (const auto& e : fs::directory_iterator(source / "configs")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("map_", 0) != 0 || e.path().extension() != ".yaml") continue;
    const std::string preset = dir + "/" + name;
    write_text(preset, "maps: {config: " + e.path().string() +
                           ", seeds: [1]}\ndamages: [intact]\nalgorithms: [ite]\nreplicates: 1\ntrials: 2\n");
    presets.emplace_back(preset);
  }
  EXPECT_GE(presets.size(), 25U) << "the shipped presets and map configs were not found";
  for (const auto& preset : presets) {
    const CommandResult r =
        run_safe_ite("experiment --dry-run --config " + preset.string() + " --out " + dir + "/out");
    EXPECT_EQ(r.exit_code, 0) << preset << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir + "/out")) << "a dry run writes nothing";
}

TEST(ExperimentConfig, ShippedPresetsAreValid) {
  const std::string dir = scratch_dir("presets");
  for (const char* preset : {"paper", "safe-ite", "quick", "perf", "benchmark", "benchmark-dev"}) {
    const CommandResult r = run_safe_ite(std::string("experiment --dry-run --config ") + SAFEITE_SOURCE_DIR +
                                         "/experiments/" + preset + ".yaml --out " + dir + "/out");
    ASSERT_EQ(r.exit_code, 0) << preset << ": " << r.err;
    EXPECT_NE(r.out.find("damages: [locked_"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir + "/out")) << "a dry run writes nothing";
  }
  const CommandResult paper =
      run_safe_ite(std::string("experiment --dry-run --config ") + SAFEITE_SOURCE_DIR +
                   "/experiments/paper.yaml --out " + dir + "/out");
  EXPECT_NE(paper.out.find("960 runs of 30 trials"), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("seeds: [1, 2, 3, 4]"), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("evaluations: 30000"), std::string::npos) << paper.out;
}

TEST(ExperimentConfig, ReValidationDefaultsToFiveNoisyAndOneNoiseFreeReRunAndIsChecked) {
  const std::string dir = scratch_dir("revalidation");
  write_text(dir + "/preset.yaml", tiny_preset());
  CommandResult r =
      run_safe_ite("experiment --dry-run --config " + dir + "/preset.yaml --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("revalidation: {noisy: 5, noise_free: 1}"), std::string::npos) << r.out;
  write_text(dir + "/off.yaml", tiny_preset() + "revalidation: {noisy: 0, noise_free: 0}\n");
  r = run_safe_ite("experiment --dry-run --config " + dir + "/off.yaml --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("revalidation: {noisy: 0, noise_free: 0}"), std::string::npos) << r.out;
  write_text(dir + "/three.yaml", tiny_preset() + "revalidation: {noisy: 3}\n");
  r = run_safe_ite("experiment --dry-run --config " + dir + "/three.yaml --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("revalidation: {noisy: 3, noise_free: 1}"), std::string::npos)
      << "a key left out keeps its default";
  expect_rejected("revalidation_range", tiny_preset() + "revalidation: {noisy: 101}\n",
                  {"revalidation.noisy", "101"});
  expect_rejected("revalidation_negative", tiny_preset() + "revalidation: {noise_free: -1}\n",
                  {"revalidation.noise_free"});
  expect_rejected("revalidation_key", tiny_preset() + "revalidation: {noisey: 1}\n",
                  {"unknown key 'revalidation.noisey'"});
  expect_rejected("revalidation_scalar", tiny_preset() + "revalidation: 5\n",
                  {"revalidation", "{noisy: N, noise_free: M}"});
}

TEST(ExperimentCommand, RefusesANonEmptyFolderWithoutResume) {
  const std::string dir = scratch_dir("nonempty");
  write_text(dir + "/preset.yaml", tiny_preset());
  fs::create_directories(dir + "/out");
  write_text(dir + "/out/notes.txt", "keep me\n");
  const CommandResult r =
      run_safe_ite("experiment --config " + dir + "/preset.yaml --out " + dir + "/out --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir + "/out/notes.txt"), "keep me\n");
  EXPECT_FALSE(fs::exists(dir + "/out/experiment.yaml"));
}

TEST(ReportCommand, FolderWithoutRunsCsvIsAClearError) {
  const std::string dir = scratch_dir("report_empty");
  const CommandResult r = run_safe_ite("report " + dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no runs.csv"), std::string::npos) << r.err;
}

TEST(ReportCommand, MissingPythonIsAClearError) {
  const std::string dir = scratch_dir("report_nopython");
  write_text(dir + "/runs.csv",
             "damage,algorithm,map,replicate,best_safe_speed,unsafe_trials,trials\n"
             "locked_hip,ite,1,1,0.1,3,5\n");
  const CommandResult bad = [&] {
    ::setenv("SAFEITE_PYTHON", "/nonexistent/python3", 1);
    CommandResult x = run_safe_ite("report " + dir);
    ::unsetenv("SAFEITE_PYTHON");
    return x;
  }();
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("/nonexistent/python3"), std::string::npos) << bad.err;
}

TEST(ExperimentConfig, ThresholdRuleAndRiskBudgetAreChecked) {
  expect_rejected("threshold_rule",
                  replace(tiny_preset(), "  seeds: [7]\n", "  seeds: [7]\n  threshold: median\n"),
                  {"maps.threshold", "per_map or pooled", "'median'"});
  expect_rejected("threshold_pooled_and_fixed",
                  replace(replace(tiny_preset(), "  seeds: [7]\n", "  seeds: [7]\n  threshold: pooled\n"),
                          "constraint_scale: 0.25", "constraint_scale: 0.25, thresholds: [1.6]"),
                  {"maps.threshold", "no adapt.thresholds"});
  // trials: 5, so a budget of 6 expected unsafe trials is absurd; so are negative ones and NaN.
  for (const char* bad : {"6", "-1", ".nan"}) {
    expect_rejected(std::string("budget_") + (bad[0] == '-'   ? "negative"
                                              : bad[0] == '.' ? "nan"
                                                              : "over"),
                    replace(replace(tiny_preset(), "[ite, moite, site, site-delta]", "[site-budget]"),
                            "constraint_scale: 0.25", std::string("constraint_scale: 0.25, budget: ") + bad),
                    {"budget"});
  }
}

}  // namespace
}  // namespace safeite::test
