// render::MapViewer's navigation over a small map (no window; recordings are made only by tick/draw).
#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/render/map_viewer.hpp"

namespace safeite::render {
namespace {

const sim::RobotModel& crawler() {
  static const sim::RobotModel robot =
      sim::RobotModel::load(std::string(SAFEITE_SOURCE_DIR) + "/configs/icub_crawler.yaml");
  return robot;
}

// A 4 x 2 grid with elites in cells (0,0), (2,0) and (3,1); (2,0) is the fastest.
qd::Archive small_map() {
  qd::ArchiveConfig c;
  c.dimensions = {{"contact", 4, 0, 1}, {"safety", 2, 0, 2}};
  c.measure_names = {"speed", "safety"};
  qd::Archive a(c, crawler().num_params());
  const std::vector<double> x(crawler().num_params(), 0.5);
  a.add(x, 0.1, std::vector<double>{0.1, 0.5}, std::vector<double>{0.1, 0.5}, 1);
  a.add(x, 0.3, std::vector<double>{0.6, 0.5}, std::vector<double>{0.3, 1.25}, 2);
  a.add(x, 0.2, std::vector<double>{0.9, 1.5}, std::vector<double>{0.2, 1.5}, 3);
  return a;
}

TEST(MapViewer, StartsAtTheBestCellAndStepsToFilledCellsAlongADimension) {
  const qd::Archive a = small_map();
  MapViewer v({"m.h5", &a, 1.0, 1.4, "safety"}, crawler(), sim::Damage());
  const std::size_t best = a.cell_from_coords({2, 0});
  EXPECT_EQ(v.cell(), best);
  v.key(ViewerKey::kPreviousCell);  // skips the empty (1,0)
  EXPECT_EQ(v.cell(), a.cell_from_coords({0, 0}));
  v.key(ViewerKey::kPreviousCell);  // nothing further: stays
  EXPECT_EQ(v.cell(), a.cell_from_coords({0, 0}));
  v.key(ViewerKey::kBestCell);
  v.key(ViewerKey::kNextCell);  // (3,0) is empty and the last bin: stays
  EXPECT_EQ(v.cell(), best);
  v.key(ViewerKey::kNextDimension);
  EXPECT_EQ(v.dimension(), 1);
  v.key(ViewerKey::kNextDimension);
  EXPECT_EQ(v.dimension(), 0);
  EXPECT_NE(v.footer().find("map: speed 0.300 m/s, safety 1.25\ndimension contact"), std::string::npos)
      << v.footer();
}

TEST(MapViewer, FramesPauseAndTheDamageTogglesOnlyWhenThereIsOne) {
  const qd::Archive a = small_map();
  MapViewer v({"m.h5", &a, 1.0, std::nullopt, "safety"}, crawler(), sim::Damage());
  v.key(ViewerKey::kFrameForward);
  EXPECT_TRUE(v.paused());
  EXPECT_EQ(v.frame(), 1u);
  v.key(ViewerKey::kFrameBack);
  v.key(ViewerKey::kFrameBack);
  EXPECT_EQ(v.frame(), 0u);
  EXPECT_NE(v.footer().find("PAUSED"), std::string::npos);
  v.key(ViewerKey::kToggleDamage);
  EXPECT_FALSE(v.damaged()) << "no damage to toggle";
  MapViewer d({"m.h5", &a, 1.0, std::nullopt, "safety"}, crawler(),
              sim::Damage::named(crawler(), "locked_hip"));
  d.key(ViewerKey::kToggleDamage);
  EXPECT_TRUE(d.damaged());
  EXPECT_THROW(MapViewer({"m.h5", &a, 1.0, std::nullopt, "safety"}, crawler(), sim::Damage(), 1),
               InvalidArgument);
}

TEST(MapViewer, AGapStaysOnWhenTheDamageIsToggledOff) {
  const qd::Archive a = small_map();
  const ViewedMap m{"m.h5", &a, 0.5, std::nullopt, "safety"};
  MapViewer nominal(m, crawler(), sim::Damage::named(crawler(), "locked_hip"));
  MapViewer gap(m, crawler(), sim::Damage::named(crawler(), "locked_hip", "gap-hard", 1));
  EXPECT_EQ(nominal.condition(false), "intact");
  EXPECT_EQ(gap.condition(false), "intact + gap-hard");
  EXPECT_EQ(gap.condition(true), "locked_hip + gap-hard");
  EXPECT_EQ(gap.recording().damage, "intact + gap-hard") << "shown intact, across the gap";
  EXPECT_NE(gap.recording().qpos.back(), nominal.recording().qpos.back()) << "the gap changes the gait";
  gap.key(ViewerKey::kToggleDamage);
  EXPECT_TRUE(gap.damaged());
  EXPECT_EQ(gap.recording().damage, "locked_hip + gap-hard");
  // a gap without a damage: nothing to toggle, the gap stays
  MapViewer only_gap(m, crawler(), sim::Damage::named(crawler(), "intact", "gap-hard", 1));
  only_gap.key(ViewerKey::kToggleDamage);
  EXPECT_FALSE(only_gap.damaged());
  EXPECT_EQ(only_gap.recording().damage, "intact + gap-hard");
}

}  // namespace
}  // namespace safeite::render
