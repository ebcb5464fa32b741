#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/qd/map_summary.hpp"

using namespace safeite;
using namespace safeite::qd;

TEST(MapSummary, DistributionQuartilesMatchNumpyLinear) {
  // numpy.percentile([4, 1, 3, 2, 10], [0, 25, 50, 75, 100]) = 1, 2, 3, 4, 10
  const Distribution d = distribution({4, 1, 3, 2, 10});
  EXPECT_EQ(d.count, 5u);
  EXPECT_DOUBLE_EQ(d.min, 1);
  EXPECT_DOUBLE_EQ(d.q1, 2);
  EXPECT_DOUBLE_EQ(d.median, 3);
  EXPECT_DOUBLE_EQ(d.q3, 4);
  EXPECT_DOUBLE_EQ(d.max, 10);
  EXPECT_DOUBLE_EQ(d.mean, 4);
  EXPECT_DOUBLE_EQ(distribution({1, 2}).q1, 1.25);
  EXPECT_THROW(distribution({}), InvalidArgument);
}

TEST(MapSummary, UnsafeShareOfTheFastestTenPercent) {
  std::vector<double> speed, safety;
  for (int i = 0; i < 20; ++i) {
    speed.push_back(i);  // fastest two: 19 and 18
    safety.push_back(i == 19 ? 3.0 : 1.0);
  }
  EXPECT_DOUBLE_EQ(unsafe_share_of_top(speed, safety, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(unsafe_share_of_top(speed, safety, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(unsafe_share_of_top(speed, safety, 5.0), 0.0);
  EXPECT_DOUBLE_EQ(unsafe_share_of_top({1.0}, {3.0}, 2.0), 1.0);  // at least one elite
  EXPECT_DOUBLE_EQ(unsafe_share_of_top({}, {}, 2.0), 0.0);
}

TEST(MapSummary, CsvHasAHeaderAndOneRowPerElite) {
  ArchiveConfig c;
  c.dimensions = {{"contact", 2, 0, 1}, {"safety", 2, 0, 2}};
  c.measure_names = {"speed", "safety"};
  Archive a(c, 2);
  a.add(std::vector<double>{0.25, 0.75}, 1.5, std::vector<double>{0.1, 1.5}, std::vector<double>{0.3, 1.5},
        4);
  a.add(std::vector<double>{0.5, 0.5}, 0.5, std::vector<double>{0.9, 0.2}, std::vector<double>{0.1, 0.2}, 9);
  const std::string csv = archive_to_csv(a);
  EXPECT_EQ(csv,
            "cell,bin.contact,bin.safety,descriptor.contact,descriptor.safety,objective,measure.speed,"
            "measure.safety,eval_index,solution.0,solution.1\n"
            "1,0,1,0.10000000000000001,1.5,1.5,0.29999999999999999,1.5,4,0.25,0.75\n"
            "2,1,0,0.90000000000000002,0.20000000000000001,0.5,0.10000000000000001,0.20000000000000001,9,0.5,"
            "0.5\n");
  EXPECT_EQ(measure_values(a, "speed"), (std::vector<double>{0.3, 0.1}));
  EXPECT_THROW(measure_values(a, "force"), InvalidArgument);
}
