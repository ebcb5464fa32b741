// Checkpoint and resume of runs with emitters (format version 4's /emitters group): a run stopped
// at half its budget and resumed from its file ends with the archive, the emitters, the scheduler
// and the thresholds of the uninterrupted run, bit for bit.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/run.hpp"

namespace fs = std::filesystem;
using namespace safeite;
using namespace safeite::qd;

namespace {

class EmitterCheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("safeite_emitters_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static MapElites make(const std::string& yaml) {
    const PlanarArm arm;
    const MapElitesConfig c = parse_map_elites_config(config::Node::parse(yaml, "map.yaml"));
    return MapElites(c, Archive(arm.archive_config(24), arm.solution_dim()), Rng(11));
  }
  static ArchiveMetadata metadata() {
    ArchiveMetadata m;
    m.config_yaml = "task: planar_arm\n";
    m.seed = 11;
    return m;
  }

  fs::path dir_;
};

// Every kind at once, under the bandit: CMA-ME, CMA-MAE (thresholds), iso+line.
const char* kMixed =
    "{initial_batch: 60, emitters: [{type: cma_me, count: 2, batch_size: 12, sigma0: 0.15},"
    " {type: cma_mae, count: 2, batch_size: 12}, {type: variation, batch_size: 24}],"
    " scheduler: {type: bandit, active: 2}, thresholds: {learning_rate: 0.05}}";

}  // namespace

TEST_F(EmitterCheckpointTest, ResumedRunEqualsTheUninterruptedOne) {
  for (const char* yaml :
       {kMixed, "{initial_batch: 60, emitters: [{type: cma_me, count: 3, batch_size: 20, restart: 7}]}",
        "{initial_batch: 60, emitters: [{type: cma_mae, count: 2}, {type: variation}], scheduler: {active: "
        "1}}"}) {
    SCOPED_TRACE(yaml);
    PlanarArmEvaluator evaluator;
    RunOptions full;
    full.max_evaluations = 6000;
    MapElites uninterrupted = make(yaml);
    run_map_elites(uninterrupted, evaluator, full);

    MapElites first = make(yaml);
    RunOptions half = full;
    half.max_evaluations = 3000;
    half.checkpoint_at_end = true;
    half.on_checkpoint = [&](const MapElites& m) { save_checkpoint(path("ckpt.h5"), m, metadata()); };
    run_map_elites(first, evaluator, half);

    ArchiveFile f = load_archive(path("ckpt.h5"));
    ASSERT_TRUE(f.emitter_state.has_value());
    {
      H5::H5File h5(path("ckpt.h5"), H5F_ACC_RDONLY);
      std::int32_t version = 0;
      h5.openAttribute("format_version").read(H5::PredType::NATIVE_INT32, &version);
      EXPECT_EQ(version, 4);
    }
    EXPECT_EQ(f.map_elites_config->emitter_pool().size(), first.scheduler().size());
    MapElites resumed = resume_map_elites(std::move(f));
    EXPECT_EQ(resumed.evaluations(), first.evaluations());
    EXPECT_EQ(resumed.next_batch_size(), first.next_batch_size());
    run_map_elites(resumed, evaluator, full);

    ASSERT_EQ(resumed.evaluations(), uninterrupted.evaluations());
    EXPECT_TRUE(resumed.archive() == uninterrupted.archive());
    EXPECT_EQ(resumed.state().rng_state, uninterrupted.state().rng_state);
    const EmitterCheckpoint a = resumed.emitter_state(), b = uninterrupted.emitter_state();
    EXPECT_TRUE(a.scheduler == b.scheduler);
    ASSERT_EQ(a.emitters.size(), b.emitters.size());
    for (std::size_t i = 0; i < a.emitters.size(); ++i) EXPECT_TRUE(a.emitters[i] == b.emitters[i]) << i;
    EXPECT_TRUE(a.thresholds == b.thresholds);
    // And the files the two write are the same content (same checksum): with the creation time
    // fixed, since the two are written at different moments.
    ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
    save_checkpoint(path("a.h5"), resumed, metadata());
    save_checkpoint(path("b.h5"), uninterrupted, metadata());
    H5::H5File fa(path("a.h5"), H5F_ACC_RDONLY), fb(path("b.h5"), H5F_ACC_RDONLY);
    auto checksum = [](H5::H5File& f) {
      H5::Attribute attr = f.openAttribute("checksum");
      std::string text(attr.getStrType().getSize(), '\0');
      attr.read(attr.getStrType(), text.data());
      return text;
    };
    EXPECT_EQ(checksum(fa), checksum(fb));
    ::unsetenv("SOURCE_DATE_EPOCH");
  }
}

TEST_F(EmitterCheckpointTest, FilesWithoutEmittersStayVersionThree) {
  MapElitesConfig c;
  c.initial_batch = 50;
  c.batch_size = 50;
  const PlanarArm arm;
  MapElites me(c, Archive(arm.archive_config(8), arm.solution_dim()), Rng(1));
  PlanarArmEvaluator evaluator;
  RunOptions o;
  o.max_evaluations = 200;
  run_map_elites(me, evaluator, o);
  save_checkpoint(path("plain.h5"), me, metadata());
  H5::H5File h5(path("plain.h5"), H5F_ACC_RDONLY);
  std::int32_t version = 0;
  h5.openAttribute("format_version").read(H5::PredType::NATIVE_INT32, &version);
  EXPECT_EQ(version, 3);
  EXPECT_FALSE(h5.nameExists("emitters"));
  EXPECT_FALSE(load_archive(path("plain.h5")).emitter_state.has_value());
}

TEST_F(EmitterCheckpointTest, ACorruptEmitterStateIsRefused) {
  MapElites me = make(kMixed);
  PlanarArmEvaluator evaluator;
  RunOptions o;
  o.max_evaluations = 600;
  run_map_elites(me, evaluator, o);
  save_checkpoint(path("c.h5"), me, metadata());
  // A flipped value in the covariance: the content checksum catches it.
  {
    H5::H5File h5(path("c.h5"), H5F_ACC_RDWR);
    H5::DataSet ds = h5.openDataSet("/emitters/emitter_0/C");
    std::vector<double> c(100);
    ds.read(c.data(), H5::PredType::NATIVE_DOUBLE);
    c[3] += 1e-9;
    ds.write(c.data(), H5::PredType::NATIVE_DOUBLE);
  }
  try {
    load_archive(path("c.h5"));
    FAIL() << "loaded a corrupt covariance";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
  // A config that names fewer emitters than the file holds.
  save_checkpoint(path("d.h5"), me, metadata());
  {
    H5::H5File h5(path("d.h5"), H5F_ACC_RDWR);
    H5::Group g = h5.openGroup("emitters");
    g.removeAttr("count");
    const std::uint64_t two = 2;
    g.createAttribute("count", H5::PredType::NATIVE_UINT64, H5::DataSpace(H5S_SCALAR))
        .write(H5::PredType::NATIVE_UINT64, &two);
  }
  try {
    load_archive(path("d.h5"));
    FAIL() << "loaded a wrong emitter count";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/emitters/count is 2 but the config has 5 emitters"),
              std::string::npos)
        << e.what();
  }
}
