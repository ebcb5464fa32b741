// CVT archives (src/qd/cvt.hpp): k-means, nearest-centroid lookup, the archive, its file and config.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/cvt.hpp"
#include "safeite/qd/map_summary.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/run.hpp"

namespace fs = std::filesystem;
using namespace safeite;
using namespace safeite::qd;

namespace {

// A 3-D box with unequal ranges, so that unit-cube and descriptor units differ.
ArchiveConfig cvt_config(std::size_t k = 64, std::size_t s = 1280) {
  ArchiveConfig c;
  c.type = ArchiveType::kCvt;
  c.dimensions = {{"a", 1, 0.0, 1.0}, {"b", 1, -2.0, 2.0}, {"c", 1, 1.0, 2.2}};
  c.measure_names = {"m"};
  c.cvt.centroids = k;
  c.cvt.samples = s;
  return c;
}

std::vector<double> random_points(std::size_t n, std::size_t d, std::uint64_t seed, double lo = 0.0,
                                  double hi = 1.0) {
  Rng rng(seed);
  std::vector<double> p(n * d);
  for (double& x : p) x = rng.uniform(lo, hi);
  return p;
}

}  // namespace

TEST(CvtCentroids, AreDeterministicForASeed) {
  const ArchiveConfig c = cvt_config();
  Rng a(5), b(5), other(6);
  const KMeansResult ra = cvt_centroids(c, a), rb = cvt_centroids(c, b), ro = cvt_centroids(c, other);
  ASSERT_EQ(ra.centroids.size(), 64u * 3u);
  EXPECT_EQ(std::memcmp(ra.centroids.data(), rb.centroids.data(), ra.centroids.size() * sizeof(double)), 0);
  EXPECT_NE(ra.centroids, ro.centroids);
  // make_archive draws from the seed's own stream: same seed, same archive.
  EXPECT_TRUE(make_archive(c, 2, 9) == make_archive(c, 2, 9));
  EXPECT_FALSE(make_archive(c, 2, 9) == make_archive(c, 2, 10));
}

TEST(CvtCentroids, KMeansIsSane) {
  const ArchiveConfig c = cvt_config(50, 2000);
  Rng rng(1);
  const KMeansResult r = cvt_centroids(c, rng);
  for (std::size_t i = 0; i < r.centroids.size(); ++i) {
    const GridDimension& d = c.dimensions[i % 3];
    EXPECT_GE(r.centroids[i], d.lower) << i;
    EXPECT_LE(r.centroids[i], d.upper) << i;
  }
  EXPECT_GE(r.iterations, 1);
  EXPECT_LE(r.iterations, c.cvt.iterations);
  EXPECT_LT(r.final_error, 0.8 * r.initial_error);  // Lloyd reduces the quantisation error
  // ... and never increases it from one step to the next.
  const std::vector<double> samples = random_points(3000, 2, 3);
  double previous = lloyd_kmeans(samples, 2, 40, 1).final_error;
  for (int it = 2; it <= 6; ++it) {
    const double e = lloyd_kmeans(samples, 2, 40, it).final_error;
    EXPECT_LE(e, previous + 1e-15) << it;
    previous = e;
  }
  EXPECT_THROW(lloyd_kmeans(samples, 2, 3001, 1), InvalidArgument);
}

namespace {

// Both searches against brute force (lowest index on a tie) on `points`, for queries in and
// around their box.
void expect_both_searches_exact(const std::vector<double>& points, std::size_t d,
                                const std::vector<double>& q, const std::string& what) {
  for (NearestSearch search : {NearestSearch::kKdTree, NearestSearch::kBucketGrid}) {
    const CentroidIndex index(points, d, search);
    ASSERT_EQ(index.search(), search);
    for (std::size_t i = 0; i < q.size() / d; ++i) {
      ASSERT_EQ(index.nearest(&q[i * d]), index.nearest_brute_force(&q[i * d]))
          << what << ", " << to_string(search) << ", d " << d << ", query " << i;
    }
  }
}

}  // namespace

TEST(CentroidIndex, BothSearchesMatchBruteForceOnRandomPoints) {
  for (std::size_t d : {1u, 2u, 3u, 4u, 5u}) {
    const std::vector<double> q = random_points(3000, d, 20 + d, -0.3, 1.3);
    expect_both_searches_exact(random_points(1500, d, 10 + d), d, q, "uniform");
    // Clustered: most points in a corner, a few far away, so most buckets are empty.
    std::vector<double> clustered = random_points(1000, d, 30 + d, 0.0, 0.05);
    for (std::size_t k = 0; k < 3 * d; ++k) clustered.push_back(0.9 + 0.03 * static_cast<double>(k % 3));
    expect_both_searches_exact(clustered, d, q, "clustered");
  }
  EXPECT_THROW(CentroidIndex({}, 2), InvalidArgument);
  EXPECT_THROW(CentroidIndex({0.1, 0.2, 0.3}, 2), InvalidArgument);
}

TEST(CentroidIndex, BothSearchesHandleTiesFlatDimensionsAndFarQueries) {
  // Duplicated points: brute force keeps the lowest index, so must both searches.
  const std::vector<double> lattice = {0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.5, 0.5, 0.0, 0.0};
  const std::vector<double> lattice_queries = {0.0, 0.0, 1.0, 0.0, 0.5, 0.5, 0.5, 0.0, 0.25, 0.25, 9.0, 0.0};
  expect_both_searches_exact(lattice, 2, lattice_queries, "ties");
  // More copies of one point than a kd-tree leaf holds, among other points.
  std::vector<double> copies = random_points(200, 2, 4);
  for (std::size_t i = 0; i < 200; i += 3) copies[2 * i] = copies[2 * i + 1] = 0.5;
  expect_both_searches_exact(copies, 2, {0.5, 0.5, 0.49, 0.51, 0.52, 0.5}, "copies");
  // A single point; one flat dimension (every point has y = 3); a box far from the origin.
  expect_both_searches_exact({0.4, 0.6}, 2, random_points(50, 2, 5, -10.0, 10.0), "one point");
  std::vector<double> flat = random_points(400, 2, 6);
  for (std::size_t i = 0; i < 400; ++i) flat[2 * i + 1] = 3.0;
  expect_both_searches_exact(flat, 2, random_points(500, 2, 7, -1.0, 4.0), "flat");
  std::vector<double> far = random_points(600, 3, 8, 1e6, 1e6 + 1e-3);
  expect_both_searches_exact(far, 3, random_points(600, 3, 9, 1e6 - 1e-4, 1e6 + 1.1e-3), "far");
  // Queries far outside the box (the archive clips nothing before the lookup).
  expect_both_searches_exact(random_points(300, 2, 11), 2, random_points(300, 2, 12, -1e9, 1e9),
                             "far queries");
}

TEST(CentroidIndex, AutoTakesTheBucketGridUpToThreeDimensions) {
  for (std::size_t d = 1; d <= 6; ++d) {
    const CentroidIndex index(random_points(20, d, d), d);
    EXPECT_EQ(index.search(), d <= kBucketGridMaxDim ? NearestSearch::kBucketGrid : NearestSearch::kKdTree)
        << d;
  }
  EXPECT_STREQ(to_string(NearestSearch::kBucketGrid), "bucket grid");
}

TEST(CvtArchive, CellsAreTheNearestCentroids) {
  const ArchiveConfig c = cvt_config();
  Archive a = make_archive(c, 2, 1);
  EXPECT_TRUE(a.is_cvt());
  EXPECT_EQ(a.num_cells(), 64u);
  // Each centroid is in its own cell, and any descriptor is in the cell of the nearest centroid
  // (distances in units of each dimension's range).
  for (std::size_t cell = 0; cell < a.num_cells(); ++cell) EXPECT_EQ(a.cell_index(a.cell_centre(cell)), cell);
  const std::vector<double> q = random_points(500, 3, 4, -0.1, 1.1);
  for (std::size_t i = 0; i < 500; ++i) {
    std::vector<double> x(3);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& d = c.dimensions[k];
      x[k] = d.lower + q[i * 3 + k] * (d.upper - d.lower);
    }
    std::size_t best = 0;
    double best_d2 = 1e300;
    for (std::size_t cell = 0; cell < a.num_cells(); ++cell) {
      const std::vector<double> cc = a.cell_centre(cell);
      double d2 = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        const double u = (x[k] - cc[k]) / (c.dimensions[k].upper - c.dimensions[k].lower);
        d2 += u * u;
      }
      if (d2 < best_d2) best_d2 = d2, best = cell;
    }
    ASSERT_EQ(a.cell_index(x), best) << i;
  }
  EXPECT_THROW(a.cell_coords(0), InvalidArgument);
  EXPECT_THROW(a.cell_from_coords({0, 0, 0}), InvalidArgument);
  const AddResult r = a.add({0.5, 0.5}, 1.0, {0.5, 0.0, 1.6}, {2.0}, 0);
  EXPECT_EQ(r.status, AddStatus::kNew);
  EXPECT_EQ(r.cell, a.cell_index(std::vector<double>{0.5, 0.0, 1.6}));
  // Centroids must be given, in bounds, and only to a CVT archive.
  EXPECT_THROW(Archive(c, 2), InvalidArgument);
  std::vector<double> bad = a.centroids();
  bad[1] = 5.0;
  EXPECT_THROW(Archive(c, 2, bad), InvalidArgument);
  const PlanarArm arm;
  EXPECT_THROW(Archive(arm.archive_config(4), 10, {0.0, 0.0}), InvalidArgument);
  // The CSV gives a CVT cell's centroid where a grid's gives its bins.
  EXPECT_EQ(archive_to_csv(a).rfind("cell,centroid.a,centroid.b,centroid.c,descriptor.a", 0), 0u);
}

class CvtFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("safeite_cvt_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CvtFileTest, CheckpointRoundTripsWithItsCentroidsAndResumes) {
  const PlanarArm arm;
  ArchiveConfig ac = arm.archive_config(1);
  ac.type = ArchiveType::kCvt;
  ac.cvt = {200, 4000, 10};
  ac.rule = ReplacementRule::kEpsilonCentre;
  ac.epsilon = 0.01;
  MapElitesConfig mc;
  mc.initial_batch = 100;
  mc.batch_size = 50;
  MapElites me(mc, make_archive(ac, arm.solution_dim(), 3), Rng(3));
  PlanarArmEvaluator evaluator;
  RunOptions options;
  options.max_evaluations = 600;
  run_map_elites(me, evaluator, options);
  ArchiveMetadata meta;
  meta.seed = 3;
  save_checkpoint(path("cvt.h5"), me, meta);

  ArchiveFile f = load_archive(path("cvt.h5"));
  EXPECT_TRUE(f.archive.is_cvt());
  EXPECT_EQ(f.archive.config().cvt.samples, 4000u);
  EXPECT_EQ(f.archive.config().cvt.iterations, 10);
  EXPECT_EQ(to_yaml(f.archive.config()), to_yaml(ac));
  EXPECT_TRUE(f.archive == me.archive());  // centroids bit for bit, elites, filled order
  EXPECT_EQ(f.archive.centroids(), me.archive().centroids());

  // Resumed and continued == uninterrupted.
  options.max_evaluations = 1000;
  MapElites resumed = resume_map_elites(std::move(f));
  run_map_elites(resumed, evaluator, options);
  run_map_elites(me, evaluator, options);
  EXPECT_TRUE(resumed.archive() == me.archive());
}

TEST(ArchiveConfig, ParsesACvtConfigAndRoundTripsThroughToYaml) {
  const ArchiveConfig c = parse_archive_config(config::Node::parse(
      "type: cvt\ncentroids: 100\nsamples: 2000\niterations: 7\n"
      "dimensions:\n  - {name: x, lower: 0, upper: 1}\n  - {name: y, lower: -1, upper: 1}\n",
      "cvt.yaml"));
  EXPECT_TRUE(c.is_cvt());
  EXPECT_EQ(c.num_cells(), 100u);
  EXPECT_EQ(c.cvt.samples, 2000u);
  EXPECT_EQ(c.cvt.iterations, 7);
  const ArchiveConfig back = parse_archive_config(config::Node::parse(to_yaml(c), "roundtrip"));
  EXPECT_EQ(to_yaml(back), to_yaml(c));
  // The default type is still the grid, whose text (and so every version-2 checksum) is unchanged.
  const ArchiveConfig grid = parse_archive_config(
      config::Node::parse("dimensions: [{name: x, bins: 4, lower: 0, upper: 1}]\n", "grid.yaml"));
  EXPECT_FALSE(grid.is_cvt());
  EXPECT_EQ(to_yaml(grid).rfind("dimensions:\n  - {name: \"x\", bins: 4,", 0), 0u) << to_yaml(grid);
}

TEST(ArchiveConfig, MalformedCvtConfigsAreRefusedNamingTheKey) {
  auto expect_error = [](const std::string& yaml, const std::string& fragment) {
    try {
      parse_archive_config(config::Node::parse(yaml, "bad.yaml"));
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const std::string dims = "dimensions: [{name: x, lower: 0, upper: 1}]\n";
  expect_error("type: cvt\ncentroids: 0\nsamples: 10\n" + dims, "centroids: expected 1..67108864, got 0");
  expect_error("type: cvt\ncentroids: -5\nsamples: 10\n" + dims, "centroids");
  expect_error("type: cvt\ncentroids: 10\nsamples: 5\n" + dims, "samples: expected samples >= centroids");
  expect_error("type: cvt\ncentroids: 100000000000\nsamples: 100000000000\n" + dims,
               "centroids: expected 1..67108864, got 100000000000");
  expect_error("type: cvt\ncentroids: 1000\nsamples: 1000000000000\n" + dims,
               "samples: expected 1..134217728, got 1000000000000");
  expect_error("type: cvt\ncentroids: 10\nsamples: 100\niterations: 0\n" + dims, "iterations");
  expect_error("type: cvt\ncentroids: 10\nsamples: 100\ndimensions: [{name: x, lower: 0, upper: .inf}]\n",
               "upper: expected [-1000000000, 1000000000], got .inf");
  expect_error("type: cvt\ncentroids: 10\nsamples: 100\ndimensions: [{name: x, lower: .nan, upper: 1}]\n",
               "lower: expected [-1000000000, 1000000000], got .nan");
  expect_error(
      "type: cvt\ncentroids: 10\nsamples: 100\ndimensions: [{name: x, bins: 3, lower: 0, upper: 1}]\n",
      "bins");
  expect_error("type: cvt\nsamples: 100\n" + dims, "centroids");
  expect_error("type: voronoi\n" + dims, "type: expected 'grid' or 'cvt'");
  expect_error("centroids: 10\ndimensions: [{name: x, bins: 3, lower: 0, upper: 1}]\n",
               "centroids is only used by type 'cvt'");
}
