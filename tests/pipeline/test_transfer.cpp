#include <gtest/gtest.h>

#include <cmath>

#include "safeite/pipeline/transfer.hpp"

namespace safeite::pipeline {
namespace {

std::vector<CellOutcome> rows() {
  // cell, map speed, map safety, valid, damaged speed, damaged safety; threshold 1.0
  return {{0, 0.40, 0.5, true, 0.10, 1.5},   // map-safe, now unsafe (fastest on the map)
          {1, 0.30, 0.8, true, 0.20, 0.9},   // map-safe, still safe
          {2, 0.20, 1.4, true, 0.25, 0.7},   // map-unsafe, now safe: the fastest safe cell
          {3, 0.10, 2.0, false, NAN, NAN},   // falls after the damage
          {4, 0.05, 0.2, true, 0.01, 0.1}};  // map-safe, still safe, slow
}

TEST(TransferAnalysis, CountsVerdictsAndFindsTheFastestSafeCells) {
  const auto j = analyse_transfer(rows(), 1.0, 2);
  EXPECT_EQ(j["cells"], 5);
  EXPECT_EQ(j["valid"], 4);
  EXPECT_EQ(j["map_safe_cells"], 3);
  EXPECT_DOUBLE_EQ(j["map_safe_still_safe"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(j["map_unsafe_cells"], 2);
  EXPECT_DOUBLE_EQ(j["map_unsafe_now_safe"].get<double>(), 0.5);
  EXPECT_EQ(j["safe_cells"], 3);
  EXPECT_EQ(j["best_safe"]["cell"], 2);
  EXPECT_EQ(j["best_safe_of_map_safe"]["cell"], 1);
  EXPECT_EQ(j["best_safe_of_map_unsafe"]["cell"], 2);
  EXPECT_EQ(j["top_safe"], 1) << "of the 2 fastest map cells (0 and 1), only 1 stays safe";
  EXPECT_EQ(j["best_safe_of_top"]["cell"], 1);
  // Safety shifts of the valid cells: 1.0, 0.1, -0.7, -0.1; an even count averages the middle two.
  EXPECT_NEAR(j["safety_shift_median"].get<double>(), 0.0, 1e-12);
  // Map speeds 0.40, 0.30, 0.20, 0.05 against damaged 0.10, 0.20, 0.25, 0.01: ranks 4,3,2,1 vs 2,3,4,1.
  EXPECT_NEAR(j["speed_rank_correlation"].get<double>(), 0.2, 1e-12);
}

TEST(TransferAnalysis, NoValidCellGivesNulls) {
  const std::vector<CellOutcome> fallen = {{0, 0.4, 0.5, false, NAN, NAN}, {1, 0.3, 0.5, false, NAN, NAN}};
  const auto j = analyse_transfer(fallen, 1.0, 30);
  EXPECT_TRUE(j["speed_rank_correlation"].is_null());
  EXPECT_TRUE(j["safety_shift_median"].is_null());
  EXPECT_TRUE(j["best_safe"].is_null());
  EXPECT_TRUE(j["map_unsafe_now_safe"].is_null()) << "no map-unsafe cell: no share";
}

TEST(TransferResult, CsvHasOneRowPerDamageAndCell) {
  TransferResult r;
  r.damages = {"locked_hip"};
  r.rows = {rows()};
  const std::string csv = r.csv();
  EXPECT_EQ(csv.rfind("damage,cell,map_speed,map_safety,valid,speed,safety\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_NE(csv.find("locked_hip,3,0.10000000000000001,2,0,nan,nan\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace safeite::pipeline
