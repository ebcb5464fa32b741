// pipeline::build_map in-process on the quadruped test robot (MuJoCo: label sim): a build that is
// killed or stopped and resumed ends as the uninterrupted one; what it writes; what it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <variant>

#include "common/error_of.hpp"
#include "pipeline_sim_fixture.hpp"
#include "safeite/core/error.hpp"
#include "safeite/pipeline/map_builder.hpp"
#include "safeite/pipeline/map_robot.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/map_summary.hpp"
#include "safeite/sim/evaluator.hpp"

namespace safeite::pipeline {
namespace {

using safeite::testing::error_of;

namespace fs = std::filesystem;
using testing::lines_of;
using testing::map_config_yaml;
using testing::scratch;
using testing::write_text;

MapBuildConfig config_in(const std::string& dir, std::uint64_t evaluations, std::uint64_t checkpoint_every,
                         std::uint64_t seed = 5) {
  write_text(dir + "/map.yaml", map_config_yaml(evaluations, checkpoint_every, seed));
  return load_map_build_config(dir + "/map.yaml");
}

MapBuildRequest quiet_request(const std::string& out, bool resume = false) {
  MapBuildRequest r;
  r.out = out;
  r.resume = resume;
  r.quiet = true;
  r.use_mpi = false;
  r.handle_signals = false;
  return r;
}

// The statistics lines without their timings (the only fields that differ between two builds).
std::vector<nlohmann::json> stats_of(const std::string& path) {
  std::vector<nlohmann::json> out;
  for (const auto& line : lines_of(path)) {
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase("elapsed_s");
    j.erase("evals_per_s");
    out.push_back(j);
  }
  return out;
}

void expect_same_map(const std::string& a, const std::string& b) {
  const qd::ArchiveFile fa = qd::load_archive(a), fb = qd::load_archive(b);
  EXPECT_FALSE(fa.archive.empty());
  EXPECT_TRUE(fa.archive == fb.archive) << a << " and " << b << " hold different archives";
  ASSERT_TRUE(fa.map_elites_state && fb.map_elites_state);
  EXPECT_EQ(fa.map_elites_state->evaluations, fb.map_elites_state->evaluations);
  EXPECT_EQ(fa.metadata.number("safety_threshold"), fb.metadata.number("safety_threshold"));
}

struct Killed : std::runtime_error {
  Killed() : std::runtime_error("killed") {}
};

TEST(MapBuilder, AKilledBuildResumesToTheUninterruptedMap) {
  const std::string dir = scratch("map_killed");
  const MapBuildConfig config = config_in(dir, 100, 40);
  const nlohmann::json whole = build_map(config, quiet_request(dir + "/whole.h5"));
  EXPECT_EQ(whole["evaluations"], 100);
  EXPECT_FALSE(whole["interrupted"].get<bool>());

  // Killed after 60 evaluations: the file holds the checkpoint at 40, the statistics go on to 60.
  MapBuildRequest killed = quiet_request(dir + "/cut.h5");
  killed.on_progress = [](const qd::RunProgress& p, const qd::ArchiveStats&) {
    if (p.evaluations == 60) throw Killed();
  };
  EXPECT_THROW(build_map(config, killed), Killed);
  EXPECT_EQ(qd::load_archive(dir + "/cut.h5").map_elites_state->evaluations, 40u);
  const nlohmann::json resumed = build_map(config, quiet_request(dir + "/cut.h5", true));
  EXPECT_EQ(resumed["evaluations"], 100);
  EXPECT_EQ(resumed["evaluations_this_run"], 60) << "evaluations 41-60 are done again";
  expect_same_map(dir + "/cut.h5", dir + "/whole.h5");
  EXPECT_EQ(stats_of(dir + "/cut.stats.jsonl"), stats_of(dir + "/whole.stats.jsonl"))
      << "the resume cuts the statistics the checkpoint does not cover";
}

// The same with CMA-ME and CMA-MAE emitters on 2 threads: each batch holds both emitters' asks.
TEST(MapBuilder, AKilledBuildWithEmittersResumesToTheUninterruptedMap) {
  const std::string dir = scratch("map_killed_emitters");
  std::string yaml = map_config_yaml(100, 40);
  yaml.replace(yaml.find("map_elites: {initial_batch: 20, batch_size: 20}"), std::string::npos,
               "map_elites: {initial_batch: 20, emitters: [{type: cma_me, batch_size: 10}, {type: cma_mae, "
               "batch_size: 10}]}\n");
  write_text(dir + "/map.yaml", yaml);
  const MapBuildConfig config = load_map_build_config(dir + "/map.yaml");
  ASSERT_TRUE(config.map_elites.has_emitters());
  build_map(config, quiet_request(dir + "/whole.h5"));
  MapBuildRequest killed = quiet_request(dir + "/cut.h5");
  killed.on_progress = [](const qd::RunProgress& p, const qd::ArchiveStats&) {
    if (p.evaluations == 60) throw Killed();
  };
  EXPECT_THROW(build_map(config, killed), Killed);
  ASSERT_TRUE(qd::load_archive(dir + "/cut.h5").emitter_state.has_value());
  build_map(config, quiet_request(dir + "/cut.h5", true));
  expect_same_map(dir + "/cut.h5", dir + "/whole.h5");
  const qd::ArchiveFile a = qd::load_archive(dir + "/cut.h5"), b = qd::load_archive(dir + "/whole.h5");
  ASSERT_TRUE(a.emitter_state && b.emitter_state);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_TRUE(a.emitter_state->emitters[i] == b.emitter_state->emitters[i]);
  EXPECT_TRUE(a.emitter_state->thresholds == b.emitter_state->thresholds);
}

TEST(MapBuilder, AStoppedBuildCheckpointsWhereItStoppedAndResumesToTheSameMap) {
  const std::string dir = scratch("map_stopped");
  const MapBuildConfig config = config_in(dir, 80, 1000);  // no checkpoint before the end
  build_map(config, quiet_request(dir + "/whole.h5"));
  MapBuildRequest stopped = quiet_request(dir + "/cut.h5");
  int batches = 0;
  stopped.on_progress = [&](const qd::RunProgress&, const qd::ArchiveStats&) { ++batches; };
  stopped.should_stop = [&] { return batches == 2; };
  const nlohmann::json first = build_map(config, stopped);
  EXPECT_TRUE(first["interrupted"].get<bool>());
  EXPECT_EQ(first["evaluations"], 40);
  EXPECT_EQ(qd::load_archive(dir + "/cut.h5").map_elites_state->evaluations, 40u) << "a final checkpoint";
  build_map(config, quiet_request(dir + "/cut.h5", true));
  expect_same_map(dir + "/cut.h5", dir + "/whole.h5");
}

// The map goes into a folder that does not exist yet (made, as experiment --out is).
TEST(MapBuilder, WritesTheMapItsConfigAndThresholdAndStopsAtWholeBatches) {
  const std::string base = scratch("map_files");
  const MapBuildConfig config = config_in(base, 70, 20);  // the 4th batch would end at 80 > 70
  const std::string dir = base + "/new/maps";
  const nlohmann::json j = build_map(config, quiet_request(dir + "/m.h5"));
  EXPECT_EQ(j["evaluations"], 60);
  EXPECT_EQ(j["map"], dir + "/m.h5");
  const qd::ArchiveFile file = qd::load_archive(dir + "/m.h5");
  EXPECT_EQ(j["filled_cells"], file.archive.size());
  EXPECT_EQ(j["cells"], 36);
  EXPECT_EQ(io::read_file(dir + "/m.config.yaml"), config.yaml);
  EXPECT_EQ(file.metadata.config_yaml, config.yaml);
  EXPECT_EQ(file.metadata.seed, 5u);
  const double threshold = calibrate_threshold(file.archive, config.threshold);
  EXPECT_EQ(j["safety_threshold"].get<double>(), threshold);
  EXPECT_EQ(file.metadata.number("safety_threshold"), threshold);
  const auto stats = stats_of(dir + "/m.stats.jsonl");
  ASSERT_FALSE(stats.empty());
  EXPECT_EQ(stats.back()["evaluations"], 60);
  EXPECT_EQ(stats.back()["filled_cells"], file.archive.size());
}

TEST(MapBuilder, RefusalsNameTheMapAndWhatToDo) {
  const std::string dir = scratch("map_refusals");
  const MapBuildConfig config = config_in(dir, 40, 20);
  const std::string out = dir + "/m.h5";
  build_map(config, quiet_request(out));
  const std::string bytes = io::read_file(out);

  std::string e = error_of([&] { build_map(config, quiet_request(out)); });
  EXPECT_EQ(e.rfind(out + ": exists; pass --resume", 0), 0u) << e;
  e = error_of([&] { build_map(config, quiet_request(out, true)); });
  EXPECT_NE(e.find("already has 40 evaluations"), std::string::npos) << e;
  e = error_of([&] { build_map(config_in(dir, 80, 20, 6), quiet_request(out, true)); });
  EXPECT_EQ(e.rfind(out + ": built with seed 5, not 6", 0), 0u) << e;
  e = error_of([&] { build_map(config, quiet_request(dir + "/missing.h5", true)); });
  EXPECT_EQ(e.rfind(dir + "/missing.h5: --resume needs an existing map checkpoint", 0), 0u) << e;
  MapBuildConfig other_grid = config_in(dir, 80, 20);
  other_grid.archive.dimensions[0].bins = 4;
  e = error_of([&] { build_map(other_grid, quiet_request(out, true)); });
  EXPECT_EQ(e.rfind(out + ": its grid or measures differ", 0), 0u) << e;
  EXPECT_EQ(io::read_file(out), bytes) << "a refused build leaves the map as it was";
}

// `physics:` in the map config (issue 27): the evaluations run on the robot with the overrides (each
// elite's stored speed is a fresh episode's there, and PGS moves them from the robot file's), while
// the map stays the robot file's (its hash: adapt takes it on that robot) and records the overrides.
TEST(MapBuilder, PhysicsOverridesRunTheEvaluationsButTheMapStaysTheRobotFilesOwn) {
  const std::string dir = scratch("map_physics");
  write_text(dir + "/pgs.yaml", map_config_yaml(40, 20) + "physics: {solver: pgs, iterations: 10}\n");
  const MapBuildConfig config = load_map_build_config(dir + "/pgs.yaml");
  const nlohmann::json j = build_map(config, quiet_request(dir + "/pgs.h5"));
  EXPECT_EQ(j["physics"].dump(), R"({"iterations":10,"solver":"pgs"})");
  const qd::ArchiveFile file = qd::load_archive(dir + "/pgs.h5");
  const sim::RobotModel robot = sim::RobotModel::load(config.robot);
  const sim::RobotModel evaluated = evaluated_robot(config, robot);
  EXPECT_EQ(evaluated.model()->opt.solver, mjSOL_PGS);
  EXPECT_EQ(file.metadata.robot_model_hash, robot.hash());
  EXPECT_NE(evaluated.hash(), robot.hash());
  EXPECT_NO_THROW(check_map_robot(dir + "/pgs.h5", file.metadata, robot, config.robot));
  EXPECT_EQ(std::get<std::string>(file.metadata.extra.at("physics")), R"({"iterations":10,"solver":"pgs"})");
  EXPECT_EQ(file.metadata.config_yaml, config.yaml);
  EXPECT_NE(io::read_file(dir + "/pgs.config.yaml").find("physics: {iterations: 10, solver: pgs}"),
            std::string::npos);

  const qd::Archive& a = file.archive;
  ASSERT_GE(a.size(), 3u);
  const std::size_t speed = qd::measure_index(a, "speed");
  sim::Evaluator on_override(evaluated), on_file(robot);
  on_override.set_duration(config.episode_duration);
  on_file.set_duration(config.episode_duration);
  int moved = 0;
  for (const std::size_t cell : a.filled_cells()) {
    const std::vector<double> x(a.solution_data(cell), a.solution_data(cell) + a.solution_dim());
    const double stored = a.measures_data(cell)[speed];
    EXPECT_EQ(on_override.evaluate(x).speed, stored) << "cell " << cell;
    if (on_file.evaluate(x).speed != stored) ++moved;
  }
  EXPECT_GT(moved, 0) << "PGS with 10 iterations left every elite's speed as the robot file's physics has it";
  write_text(dir + "/plain.yaml", map_config_yaml(40, 20));
  build_map(load_map_build_config(dir + "/plain.yaml"), quiet_request(dir + "/plain.h5"));
  EXPECT_FALSE(qd::load_archive(dir + "/plain.h5").archive == a) << "the same seed without the block";
}

// A resume keeps the physics a map was built with: another block (or none) is refused, the same goes on.
TEST(MapBuilder, ResumeRefusesOtherPhysicsOverrides) {
  const std::string dir = scratch("map_physics_resume");
  write_text(dir + "/pgs.yaml", map_config_yaml(80, 20) + "physics: {solver: pgs, iterations: 10}\n");
  write_text(dir + "/cg.yaml", map_config_yaml(80, 20) + "physics: {solver: cg}\n");
  const MapBuildConfig pgs = load_map_build_config(dir + "/pgs.yaml");
  const std::string out = dir + "/m.h5", plain_out = dir + "/plain.h5";
  MapBuildConfig first = pgs;
  first.evaluations = 40;
  build_map(first, quiet_request(out));
  build_map(config_in(dir, 40, 20), quiet_request(plain_out));
  const std::string bytes = io::read_file(out);

  std::string e = error_of([&] { build_map(config_in(dir, 80, 20), quiet_request(out, true)); });
  EXPECT_EQ(e, out + R"(: built with physics overrides {"iterations":10,"solver":"pgs"}, not none )"
                     "(give the map config the map's physics: block to resume)");
  e = error_of([&] { build_map(load_map_build_config(dir + "/cg.yaml"), quiet_request(out, true)); });
  EXPECT_NE(e.find(R"(not {"solver":"cg"})"), std::string::npos) << e;
  e = error_of([&] { build_map(pgs, quiet_request(plain_out, true)); });
  EXPECT_EQ(
      e.rfind(plain_out + R"(: built with physics overrides none, not {"iterations":10,"solver":"pgs"})", 0),
      0u)
      << e;
  EXPECT_EQ(io::read_file(out), bytes) << "a refused resume leaves the map as it was";
  EXPECT_EQ(build_map(pgs, quiet_request(out, true))["evaluations"], 80);
}

// build_maps across [nominal, gap-test]: planned first (paths, each config across its profile,
// refusals before anything is written), then built one after another, each map the one that
// build_map makes of its planned config.
TEST(MapBuilder, BuildsOneMapPerGapProfile) {
  const std::string dir = scratch("map_profiles");
  const MapBuildConfig config = config_in(dir, 40, 20);
  const std::string out = dir + "/m.h5";
  const std::vector<ProfileMapBuild> maps = plan_profile_maps(config, {"nominal", "gap-test"}, out);
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0].out, dir + "/m.nominal.h5");
  EXPECT_EQ(maps[1].out, dir + "/m.gap-test.h5");
  EXPECT_EQ(maps[0].config.gap, "");
  EXPECT_EQ(maps[1].config.gap, "gap-test");
  EXPECT_EQ(maps[0].config.yaml, config.yaml);
  EXPECT_EQ(profile_map_path(out, "none"), dir + "/m.nominal.h5");
  EXPECT_EQ(profile_map_path(out, "/p/my-gap.yaml"), dir + "/m.my-gap.h5");

  std::string e = error_of([&] { plan_profile_maps(config, {"nominal", "gap-extreme"}, out); });
  EXPECT_EQ(e.rfind("gap profile gap-extreme: ", 0), 0u) << e;
  e = error_of([&] { plan_profile_maps(config, {"gap-test", "nominal", "none"}, out); });
  EXPECT_EQ(e, "gap profile none is named twice (one map each)");

  std::vector<std::string> built;
  const nlohmann::json j =
      build_maps(maps, quiet_request(out), [&](const ProfileMapBuild& m, const nlohmann::json& summary) {
        built.push_back(m.profile);
        EXPECT_EQ(summary["map"], m.out);
      });
  EXPECT_EQ(built, (std::vector<std::string>{"nominal", "gap-test"}));
  ASSERT_EQ(j["maps"].size(), 2u);
  EXPECT_FALSE(fs::exists(out));
  const qd::ArchiveFile across = qd::load_archive(dir + "/m.gap-test.h5");
  EXPECT_EQ(across.metadata.config_yaml, maps[1].config.yaml);
  EXPECT_TRUE(across.metadata.extra.count("gap_profile"));
  build_map(config, quiet_request(dir + "/plain.h5"));
  expect_same_map(dir + "/plain.h5", dir + "/m.nominal.h5");
}

// A build of several maps stopped in the first: the later maps are not started; --resume finishes
// the first and builds the rest, a second --resume finds every map done; each map is the one of an
// uninterrupted build.
TEST(MapBuilder, AStoppedBuildOfSeveralMapsResumesAtTheMapItWasCutIn) {
  const std::string dir = scratch("map_profiles_stopped");
  const MapBuildConfig config = config_in(dir, 80, 1000);
  const std::vector<ProfileMapBuild> whole =
      plan_profile_maps(config, {"nominal", "gap-test"}, dir + "/w.h5");
  build_maps(whole, quiet_request(dir + "/w.h5"));
  const std::vector<ProfileMapBuild> maps = plan_profile_maps(config, {"nominal", "gap-test"}, dir + "/m.h5");
  MapBuildRequest stopped = quiet_request(dir + "/m.h5");
  int batches = 0;
  stopped.on_progress = [&](const qd::RunProgress&, const qd::ArchiveStats&) { ++batches; };
  stopped.should_stop = [&] { return batches == 2; };
  nlohmann::json j = build_maps(maps, stopped);
  ASSERT_EQ(j["maps"].size(), 1u) << j.dump();
  EXPECT_TRUE(j["maps"][0]["interrupted"].get<bool>());
  EXPECT_FALSE(fs::exists(maps[1].out)) << "the map after the cut is not started";
  j = build_maps(maps, quiet_request(dir + "/m.h5", true));
  ASSERT_EQ(j["maps"].size(), 2u) << j.dump();
  EXPECT_EQ(j["maps"][0]["evaluations_this_run"], 40);
  j = build_maps(maps, quiet_request(dir + "/m.h5", true));
  EXPECT_TRUE(j["maps"].empty()) << "every map done: nothing built again";
  expect_same_map(maps[0].out, whole[0].out);
  expect_same_map(maps[1].out, whole[1].out);
}

}  // namespace
}  // namespace safeite::pipeline
