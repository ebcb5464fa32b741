// Writes small example maps (checkpoints with extra metadata):
//   qd_write_example_map OUT.h5            planar arm, 16x16 grid (the h5py snippet test)
//   qd_write_example_map OUT.h5 crawler5d  a synthetic 5-D map shaped like the crawler's
//                                          (4 contact fractions x safety; measures speed, safety)
//                                          with a safety_threshold, to try `map show --heatmap`.
//   qd_write_example_map OUT.h5 arm_cvt    the planar arm in a CVT archive of 200 centroids
//   qd_write_example_map OUT.h5 crawler5d_cvt  the synthetic 5-D map in a CVT archive of 500 centroids
#include <cmath>
#include <iostream>
#include <string>

#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/cvt.hpp"
#include "safeite/qd/map_summary.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/run.hpp"

using namespace safeite::qd;

namespace {

// Contacts = smooth functions of the genes; safety grows with speed, so fast elites are unsafe.
Evaluation synthetic_crawler(const std::vector<double>& x, std::uint64_t) {
  Evaluation e;
  for (int limb = 0; limb < 4; ++limb) {
    e.descriptor.push_back(0.5 + 0.5 * std::sin(3.0 * x[limb] + 2.0 * x[limb + 4] - 1.5));
  }
  const double effort = (x[4] + x[5] + x[6] + x[7]) / 4.0;
  const double speed = 0.45 * effort * (1.0 - 0.5 * std::abs(e.descriptor[0] - e.descriptor[3]));
  const double safety = 1.0 + 1.4 * effort * effort + 0.3 * x[0] * x[2];
  e.descriptor.push_back(safety);
  e.objective = speed;
  e.measures = {speed, safety};
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: qd_write_example_map OUT.h5 [arm|crawler5d|arm_cvt|crawler5d_cvt]\n";
    return 2;
  }
  const std::string kind = argc == 3 ? argv[2] : "arm";
  ArchiveMetadata meta;
  meta.seed = 1;
  const bool cvt = kind.size() > 4 && kind.compare(kind.size() - 4, 4, "_cvt") == 0;
  auto as_cvt = [cvt](ArchiveConfig c, std::size_t k) {
    if (!cvt) return c;
    c.type = ArchiveType::kCvt;
    for (auto& d : c.dimensions) d.bins = 1;
    c.cvt = {k, 20 * k, 20};
    return c;
  };
  if (kind == "arm" || kind == "arm_cvt") {
    const PlanarArm arm;
    MapElites me(MapElitesConfig{}, make_archive(as_cvt(arm.archive_config(16), 200), arm.solution_dim(), 1),
                 safeite::Rng(1));
    PlanarArmEvaluator evaluator;
    RunOptions options;
    options.max_evaluations = 2000;
    run_map_elites(me, evaluator, options);
    meta.config_yaml = "task: planar_arm\n";
    meta.extra["safety_threshold"] = 0.5;
    save_checkpoint(argv[1], me, meta);
  } else if (kind == "crawler5d" || kind == "crawler5d_cvt") {
    ArchiveConfig c;
    for (const char* limb :
         {"contact_left_arm", "contact_right_arm", "contact_left_leg", "contact_right_leg"}) {
      c.dimensions.push_back({limb, 5, 0.0, 1.0});
    }
    c.dimensions.push_back({"safety", 10, 1.0, 2.5});
    c.measure_names = {"speed", "safety"};
    MapElites me(MapElitesConfig{}, make_archive(as_cvt(c, 500), 8, 1), safeite::Rng(1));
    SerialEvaluator evaluator(synthetic_crawler);
    RunOptions options;
    options.max_evaluations = 20000;
    run_map_elites(me, evaluator, options);
    meta.config_yaml = "task: synthetic_crawler5d\n";
    meta.extra["safety_threshold"] = distribution(measure_values(me.archive(), "safety")).median;
    meta.extra["safety_threshold_rule"] = std::string("median of the elites' safety");
    save_checkpoint(argv[1], me, meta);
  } else {
    std::cerr << "unknown kind '" << kind << "'\n";
    return 2;
  }
  return 0;
}
