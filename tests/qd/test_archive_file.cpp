#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/version.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/run.hpp"
#include "safeite/qd/stats_writer.hpp"

namespace fs = std::filesystem;
using namespace safeite;
using namespace safeite::qd;

namespace {

class ArchiveFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("safeite_qd_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static MapElites make(std::uint64_t seed) {
    const PlanarArm arm;
    MapElitesConfig c;
    c.initial_batch = 100;
    c.batch_size = 50;
    ArchiveConfig ac = arm.archive_config(24);
    ac.rule = ReplacementRule::kEpsilonCentre;
    ac.epsilon = 0.01;
    return MapElites(c, Archive(ac, arm.solution_dim()), Rng(seed));
  }

  static ArchiveMetadata metadata(std::uint64_t seed) {
    ArchiveMetadata m;
    m.config_yaml = "task: planar_arm\nseed: " + std::to_string(seed) + "\n";
    m.robot_model_hash = "0123456789abcdef";
    m.seed = seed;
    m.extra["safety_threshold"] = 1.63;
    m.extra["note"] = std::string("unit test");
    return m;
  }

  // A checkpoint of a short planar-arm run.
  std::string write_checkpoint(const std::string& name, std::uint64_t evals = 600) {
    MapElites me = make(7);
    PlanarArmEvaluator evaluator;
    RunOptions options;
    options.max_evaluations = evals;
    run_map_elites(me, evaluator, options);
    save_checkpoint(path(name), me, metadata(7));
    return path(name);
  }

  void expect_io_error(const std::string& file, const std::string& fragment) {
    try {
      load_archive(file);
      ADD_FAILURE() << "loaded " << file;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << "message does not name the file";
    }
  }

  fs::path dir_;
};

std::string bytes_of(const std::string& p) { return io::read_file(p); }

void write_bytes(const std::string& p, const std::string& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << b;
}

}  // namespace

TEST_F(ArchiveFileTest, CheckpointRoundTripsEverything) {
  MapElites me = make(7);
  PlanarArmEvaluator evaluator;
  RunOptions options;
  options.max_evaluations = 1000;
  run_map_elites(me, evaluator, options);
  save_checkpoint(path("map.h5"), me, metadata(7));
  const ArchiveFile f = load_archive(path("map.h5"));
  EXPECT_TRUE(f.archive == me.archive());
  EXPECT_EQ(to_yaml(f.archive.config()), to_yaml(me.archive().config()));
  EXPECT_EQ(f.metadata.config_yaml, metadata(7).config_yaml);
  EXPECT_EQ(f.metadata.robot_model_hash, "0123456789abcdef");
  EXPECT_EQ(f.metadata.seed, 7u);
  EXPECT_EQ(f.metadata.evaluations, me.evaluations());
  EXPECT_EQ(f.metadata.software_version, kVersion);
  EXPECT_EQ(f.metadata.created_utc.size(), 20u);
  EXPECT_DOUBLE_EQ(f.metadata.number("safety_threshold"), 1.63);
  EXPECT_EQ(std::get<std::string>(f.metadata.extra.at("note")), "unit test");
  EXPECT_THROW(f.metadata.number("note"), InvalidArgument);
  ASSERT_TRUE(f.is_checkpoint());
  EXPECT_EQ(f.map_elites_state->rng_state, me.state().rng_state);
  EXPECT_EQ(f.map_elites_state->batches, me.batches());
  EXPECT_EQ(f.map_elites_config->batch_size, 50u);
  // No temporary file is left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(ArchiveFileTest, PlainArchiveLoadsButCannotBeResumed) {
  MapElites me = make(8);
  PlanarArmEvaluator evaluator;
  RunOptions options;
  options.max_evaluations = 300;
  run_map_elites(me, evaluator, options);
  save_archive(path("plain.h5"), me.archive(), metadata(8));
  ArchiveFile f = load_archive(path("plain.h5"));
  EXPECT_TRUE(f.archive == me.archive());
  EXPECT_FALSE(f.is_checkpoint());
  EXPECT_THROW(resume_map_elites(std::move(f)), IoError);
}

TEST_F(ArchiveFileTest, EmptyArchiveRoundTrips) {
  const PlanarArm arm;
  const Archive empty(arm.archive_config(8), arm.solution_dim());
  save_archive(path("empty.h5"), empty, {});
  const ArchiveFile f = load_archive(path("empty.h5"));
  EXPECT_TRUE(f.archive.empty());
  EXPECT_EQ(f.archive.num_cells(), 64u);
}

TEST_F(ArchiveFileTest, ResumedRunGivesTheBitIdenticalArchive) {
  PlanarArmEvaluator evaluator;
  // Uninterrupted.
  MapElites full = make(42);
  RunOptions options;
  options.max_evaluations = 5000;
  run_map_elites(full, evaluator, options);

  // Interrupted: checkpoints every 1000 evaluations (at 1050 and 2000 with batches of 100 + 50k),
  // "killed" after 2600, then resumed from the last checkpoint file.
  {
    MapElites first = make(42);
    RunOptions o = options;
    o.checkpoint_every = 1000;
    o.checkpoint_at_end = false;
    o.on_checkpoint = [&](const MapElites& m) { save_checkpoint(path("ckpt.h5"), m, metadata(42)); };
    o.should_stop = [&] { return first.evaluations() >= 2600; };
    const RunSummary s = run_map_elites(first, evaluator, o);
    ASSERT_TRUE(s.stopped);
  }
  ArchiveFile f = load_archive(path("ckpt.h5"));
  ASSERT_EQ(f.map_elites_state->evaluations, 2000u);
  MapElites resumed = resume_map_elites(std::move(f));
  const RunSummary s = run_map_elites(resumed, evaluator, options);
  EXPECT_EQ(s.evaluations_this_run, 3000u);
  EXPECT_EQ(resumed.evaluations(), full.evaluations());
  EXPECT_TRUE(resumed.archive() == full.archive()) << "resumed archive differs from the uninterrupted one";
  EXPECT_EQ(resumed.state().rng_state, full.state().rng_state);

  // And through a file again: the saved maps are equal too.
  save_checkpoint(path("a.h5"), full, metadata(42));
  save_checkpoint(path("b.h5"), resumed, metadata(42));
  EXPECT_TRUE(load_archive(path("a.h5")).archive == load_archive(path("b.h5")).archive);
}

TEST_F(ArchiveFileTest, MissingAndNonHdf5FilesAreRejected) {
  expect_io_error(path("missing.h5"), "no such file");
  write_bytes(path("text.h5"), "dimensions: [x]\nthis is not a map\n");
  expect_io_error(path("text.h5"), "not an HDF5 file");
  write_bytes(path("zero.h5"), "");
  expect_io_error(path("zero.h5"), "not an HDF5 file");
}

TEST_F(ArchiveFileTest, TruncatedFilesAreRejected) {
  const std::string good = write_checkpoint("good.h5");
  const std::string bytes = bytes_of(good);
  for (const double keep : {0.9, 0.5, 0.1}) {
    const std::string p = path("truncated.h5");
    write_bytes(p, bytes.substr(0, static_cast<std::size_t>(bytes.size() * keep)));
    EXPECT_THROW(load_archive(p), IoError) << "kept " << keep;
  }
}

TEST_F(ArchiveFileTest, ForeignHdf5FilesAreRejected) {
  H5::Exception::dontPrint();
  {
    H5::H5File f(path("foreign.h5"), H5F_ACC_TRUNC);
    f.createGroup("data");
  }
  expect_io_error(path("foreign.h5"), "not a safe-ite map");
  {
    H5::H5File f(path("pyribs.h5"), H5F_ACC_TRUNC);
    H5::StrType t(H5::PredType::C_S1, 14);
    f.createAttribute("format", t, H5::DataSpace(H5S_SCALAR)).write(t, "pyribs-archive");
  }
  expect_io_error(path("pyribs.h5"), "format attribute is 'pyribs-archive'");
  {
    // Variable-length text is never read (HDF5's global heap; docs/archive-format.md).
    H5::H5File f(path("vlen.h5"), H5F_ACC_TRUNC);
    H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
    const char* v = "safe-ite-map";
    f.createAttribute("format", t, H5::DataSpace(H5S_SCALAR)).write(t, &v);
  }
  expect_io_error(path("vlen.h5"), "not a safe-ite map (its 'format' attribute is variable-length text");
}

TEST_F(ArchiveFileTest, OtherFormatVersionsAreRejected) {
  const std::string p = write_checkpoint("v5.h5");
  {
    H5::H5File f(p, H5F_ACC_RDWR);
    f.removeAttr("format_version");
    const std::int32_t v = kArchiveFormatVersion + 1;
    f.createAttribute("format_version", H5::PredType::NATIVE_INT32, H5::DataSpace(H5S_SCALAR))
        .write(H5::PredType::NATIVE_INT32, &v);
  }
  expect_io_error(p, "unsupported archive format version 5");
}

TEST_F(ArchiveFileTest, VariableLengthTextIsRefusedWithoutReadingIt) {
  const std::string p = write_checkpoint("vlen_meta.h5");
  {
    H5::H5File f(p, H5F_ACC_RDWR);
    H5::Group g = f.openGroup("metadata");
    g.removeAttr("config_yaml");
    H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
    const char* v = "task: planar_arm\n";
    g.createAttribute("config_yaml", t, H5::DataSpace(H5S_SCALAR)).write(t, &v);
  }
  expect_io_error(p, "attribute '/metadata/config_yaml' is a variable-length string");
}

TEST_F(ArchiveFileTest, OversizedTextIsRefused) {
  // A string width that would need more than 16 MiB of text for one object.
  const std::string p = write_checkpoint("wide.h5");
  {
    H5::H5File f(p, H5F_ACC_RDWR);
    f.unlink("/grid/names");
    const hsize_t n = 2;
    H5::StrType t(H5::PredType::C_S1, std::size_t{9} << 20);
    f.createDataSet("/grid/names", t, H5::DataSpace(1, &n));
  }
  expect_io_error(p, "dataset '/grid/names' claims strings of 9437184 bytes");
}

TEST_F(ArchiveFileTest, EditedContentIsDetected) {
  // Changing an objective: the file stays valid HDF5, only the content checksum catches it.
  const std::string p = write_checkpoint("edited.h5");
  {
    H5::H5File f(p, H5F_ACC_RDWR);
    H5::DataSet ds = f.openDataSet("/elites/objective");
    hsize_t n = 0;
    ds.getSpace().getSimpleExtentDims(&n);
    std::vector<double> v(n);
    ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    v[0] += 0.5;
    ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
  }
  expect_io_error(p, "checksum");
  // Shapes that do not match the grid.
  const std::string q = write_checkpoint("shape.h5");
  {
    H5::H5File f(q, H5F_ACC_RDWR);
    f.unlink("/elites/eval_index");
    const hsize_t one = 1;
    f.createDataSet("/elites/eval_index", H5::PredType::NATIVE_UINT64, H5::DataSpace(1, &one));
  }
  expect_io_error(q, "/elites/eval_index' has shape [1]");
}

TEST_F(ArchiveFileTest, FlippedBytesAreNeverLoadedSilently) {
  const std::string good = write_checkpoint("good.h5", 300);
  const ArchiveFile original = load_archive(good);
  const std::string bytes = bytes_of(good);
  int rejected = 0, identical = 0;
  const std::size_t step = std::max<std::size_t>(1, bytes.size() / 97);
  for (std::size_t pos = 0; pos < bytes.size(); pos += step) {
    std::string corrupt = bytes;
    corrupt[pos] = static_cast<char>(corrupt[pos] ^ 0x5a);
    const std::string p = path("flip.h5");
    write_bytes(p, corrupt);
    try {
      const ArchiveFile f = load_archive(p);
      // Loading is only acceptable if the flip hit unused bytes: the content must be unchanged.
      ASSERT_TRUE(f.archive == original.archive) << "byte " << pos << " changed the archive silently";
      ASSERT_EQ(f.metadata.config_yaml, original.metadata.config_yaml) << "byte " << pos;
      ASSERT_EQ(f.map_elites_state->rng_state, original.map_elites_state->rng_state) << "byte " << pos;
      ++identical;
    } catch (const IoError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST_F(ArchiveFileTest, BadExtraMetadataIsRejectedOnSave) {
  const PlanarArm arm;
  const Archive a(arm.archive_config(8), arm.solution_dim());
  ArchiveMetadata m;
  m.extra["a/b"] = 1.0;
  EXPECT_THROW(save_archive(path("x.h5"), a, m), InvalidArgument);
  m.extra.clear();
  m.extra["nan"] = std::nan("");
  EXPECT_THROW(save_archive(path("x.h5"), a, m), InvalidArgument);
  EXPECT_FALSE(fs::exists(path("x.h5")));
  EXPECT_THROW(save_archive(path("no/such/dir/x.h5"), a, {}), IoError);
}

TEST_F(ArchiveFileTest, AResumedStatsWriterCutsTheLinesBeyondItsCheckpoint) {
  // A run killed after its checkpoint at 400 evaluations had written lines up to 600 and half a line.
  std::string before;
  for (int e : {200, 400, 600}) before += "{\"evaluations\":" + std::to_string(e) + ",\"elapsed_s\":1.0}\n";
  io::atomic_write_file(path("stats.jsonl"), before + "{\"evaluations\":8");
  { StatsWriter resumed(path("stats.jsonl"), 200, true, 400); }
  EXPECT_EQ(io::read_file(path("stats.jsonl")), before.substr(0, before.find("{\"evaluations\":600")));
  // Appending where the checkpoint was keeps every line.
  { StatsWriter resumed(path("stats.jsonl"), 200, true, 400); }
  EXPECT_EQ(io::read_file(path("stats.jsonl")), before.substr(0, before.find("{\"evaluations\":600")));
  { StatsWriter fresh(path("stats.jsonl"), 200, false); }
  EXPECT_EQ(io::read_file(path("stats.jsonl")), "");
}

TEST_F(ArchiveFileTest, StatsWriterWritesOneLinePerInterval) {
  MapElites me = make(9);
  PlanarArmEvaluator evaluator;
  StatsWriter stats(path("stats.jsonl"), 200, false);
  RunOptions options;
  options.max_evaluations = 1000;  // 100 + 18 * 50
  options.on_batch = [&](const MapElites& m, const RunProgress&) { stats.update(m); };
  run_map_elites(me, evaluator, options);
  stats.update(me, true);
  const std::string text = io::read_file(path("stats.jsonl"));
  std::vector<nlohmann::json> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    lines.push_back(nlohmann::json::parse(text.substr(start, end - start)));
  }
  ASSERT_EQ(lines.size(), 5u);  // at 200, 400, 600, 800, 1000
  EXPECT_EQ(lines[0]["evaluations"], 200);
  EXPECT_EQ(lines.back()["evaluations"], 1000);
  EXPECT_EQ(lines.back()["filled_cells"], me.archive().size());
  for (const char* key : {"evals_per_s", "qd_score", "best_objective", "invalid_evaluations", "coverage"}) {
    EXPECT_TRUE(lines.back().contains(key)) << key;
  }
}

// tests/data/qd/planar_arm_v2.h5 was written by `qd_write_example_map OUT arm` with format version 2
// (16x16 planar-arm grid, default MAP-Elites config, seed 1, 1992 evaluations; the same run as
// planar_arm_v1.h5, written by version 0.1.0). It guards backward compatibility: every later build
// must still load and resume it. The ctest qd_convert_v1 runs this test on the output of
// scripts/convert_archive_v1.py for planar_arm_v1.h5 (SAFEITE_GOLDEN_MAP).
TEST(ArchiveFileGolden, FileStillLoadsAndResumes) {
  const char* env = std::getenv("SAFEITE_GOLDEN_MAP");
  const std::string golden =
      env != nullptr ? std::string(env) : std::string(SAFEITE_SOURCE_DIR) + "/tests/data/qd/planar_arm_v2.h5";
  ArchiveFile f = load_archive(golden);
  EXPECT_EQ(f.archive.size(), 168u);
  EXPECT_EQ(f.archive.num_cells(), 256u);
  EXPECT_DOUBLE_EQ(f.archive.stats().best_objective, -0.04712762800718279);
  EXPECT_EQ(f.metadata.seed, 1u);
  EXPECT_EQ(f.metadata.evaluations, 1992u);
  EXPECT_EQ(f.metadata.created_utc.size(), 20u);
  EXPECT_EQ(f.metadata.created_utc.rfind("2026-12-13T", 0), 0u) << f.metadata.created_utc;
  EXPECT_DOUBLE_EQ(f.metadata.number("safety_threshold"), 0.5);
  ASSERT_TRUE(f.is_checkpoint());

  // Resuming the file and continuing gives what a fresh run computes: the archive, RNG and
  // operators of this build reproduce the run that wrote it (a deliberate change of the RNG or
  // the operators must regenerate the file and say so).
  PlanarArmEvaluator evaluator;
  RunOptions options;
  options.max_evaluations = 2504;
  MapElites resumed = resume_map_elites(std::move(f));
  run_map_elites(resumed, evaluator, options);
  const PlanarArm arm;
  MapElites fresh(MapElitesConfig{}, Archive(arm.archive_config(16), arm.solution_dim()), Rng(1));
  run_map_elites(fresh, evaluator, options);
  EXPECT_EQ(fresh.evaluations(), 2504u);
  EXPECT_TRUE(resumed.archive() == fresh.archive());
}

// Version 1 stored text as variable-length strings, which this build never reads.
TEST(ArchiveFileGolden, VersionOneFileIsRefusedWithAConversionHint) {
  const std::string v1 = std::string(SAFEITE_SOURCE_DIR) + "/tests/data/qd/planar_arm_v1.h5";
  try {
    load_archive(v1);
    FAIL() << "loaded a version-1 file";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("archive format version 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scripts/convert_archive_v1.py"), std::string::npos) << e.what();
  }
}
