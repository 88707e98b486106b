#include <gtest/gtest.h>

#include <cmath>

#include "thermal_voxels_synthetic.hpp"
#include "vantage/thermal_model/thermal_voxel_model.hpp"

namespace vantage::thermal_model {
namespace {

using synthetic::SamplePlane;
using synthetic::SampleSpec;

// 18 °C at the foot of the wall rising 1 K per metre, 0.2 K per metre along it.
double Stratified(const Eigen::Vector3d& point) { return 18.0 + 1.0 * point.z() + 0.2 * point.y(); }

TEST(ThermalVoxels, EachVoxelHoldsTheWeightedMeanOfItsPoints) {
  const Plane wall = synthetic::WallAtX(1, 0.0, 0.0, 4.0, 2.5);
  ThermalVoxelModel model;
  model.SetPlanes({wall});
  SampleSpec spec;
  for (std::uint32_t scan = 0; scan < 3; ++scan) {
    spec.seed = 10 + scan;
    model.AddScan(scan, SamplePlane(wall, Stratified, spec));
  }
  ASSERT_EQ(model.Maps().size(), 1u);
  const PlaneThermalMap& map = model.Maps().front();
  EXPECT_NEAR(map.AreaM2(), 10.0, 0.05);
  EXPECT_NEAR(map.SensedShare(), 1.0, 0.01);
  double worst_k = 0.0;
  double spread_sum = 0.0;
  int sensed = 0;
  for (int row = 0; row < map.rows; ++row) {
    for (int column = 0; column < map.columns; ++column) {
      const std::size_t index = map.Index(column, row);
      if (!map.Sensed(index)) continue;
      ++sensed;
      // About 3 scans × 6 points per 5 cm voxel: the mean's noise is 0.4 / √18 ≈ 0.1 K, the field's change within a
      // voxel ±0.03 K.
      const double truth = Stratified(map.CellCentreMission(column, row));
      worst_k = std::max(worst_k, std::abs(map.cells[index].mean_c - truth));
      spread_sum += map.cells[index].spread_k;
      EXPECT_GE(map.cells[index].count, 6u);
    }
  }
  EXPECT_LT(worst_k, 0.6);
  EXPECT_NEAR(spread_sum / sensed, 0.4, 0.06);
}

TEST(ThermalVoxels, SensedShareGrowsWithTheScansAndCountsOnlyStructure) {
  const Plane wall = synthetic::WallAtX(1, 0.0, 0.0, 4.0, 2.5);
  const Plane floor = synthetic::FloorRect(2, 0.0, 4.0, 0.0, 4.0);
  Plane table = synthetic::FloorRect(3, 1.0, 2.0, 1.0, 2.0);
  table.label = PlaneLabel::kOther;
  ThermalVoxelModel model;
  model.SetPlanes({wall, floor, table});
  ASSERT_EQ(model.Maps().size(), 2u);  // the table is not structural
  EXPECT_EQ(model.SensedShare(), 0.0);
  SampleSpec half;
  half.coverage_max_u_m = 0.0;  // the frame's origin is the wall's centroid: half the wall
  model.AddScan(7, SamplePlane(wall, Stratified, half));
  EXPECT_NEAR(model.MapOf(1)->SensedShare(), 0.5, 0.02);
  EXPECT_NEAR(model.SensedShare(), 0.5 * 10.0 / 26.0, 0.01);
  model.AddScan(8, SamplePlane(
                       floor, [](const Eigen::Vector3d&) { return 17.0; }, SampleSpec{}));
  EXPECT_NEAR(model.SensedShare(), (5.0 + 16.0) / 26.0, 0.01);
  // Scan 7 again with its poses moved: it replaces the first half, not adds to it.
  SampleSpec other_half;
  other_half.coverage_min_u_m = 0.0;
  model.AddScan(7, SamplePlane(wall, Stratified, other_half));
  EXPECT_NEAR(model.MapOf(1)->SensedShare(), 0.5, 0.02);
  model.RemoveScan(7);
  // Only the floor's points in the corner, nearer the wall than the floor, remain on it.
  EXPECT_LT(model.MapOf(1)->SensedShare(), 0.01);
}

TEST(ThermalVoxels, OnlySurfacePointsInsideThePolygonCount) {
  const Plane wall =
      synthetic::WallAtX(1, 0.0, 0.0, 4.0, 2.5, {{{0, 1, 0.9}, {0, 2, 0.9}, {0, 2, 2.1}, {0, 1, 2.1}}});  // a window
  const Plane floor = synthetic::FloorRect(2, 0.0, 4.0, 0.0, 4.0);
  ThermalVoxelModel model;
  model.SetPlanes({wall, floor});
  ThermalPoints points;
  const auto add = [&](Eigen::Vector3d point, float temperature) {
    points.points_mission.push_back(point);
    points.temperature_c.push_back(temperature);
    points.weight.push_back(1.0f);
  };
  add({0.02, 3.01, 1.01}, 20.0f);  // on the wall
  add({0.30, 3.01, 1.01}, 99.0f);  // a person 30 cm in front of it
  add({0.01, 1.51, 1.51}, 99.0f);  // in the window (the garden behind)
  add({0.01, 5.01, 1.01}, 99.0f);  // beyond the wall's end
  add({0.02, 2.01, 0.01}, 15.0f);  // the corner: 1 cm above the floor, 2 cm off the wall: the floor's
  add({1.0, 1.0, 0.0}, 16.0f);
  add({1.0, 1.0, 0.0}, std::nanf(""));  // no temperature
  model.AddScan(1, points);
  const PlaneThermalMap& on_wall = *model.MapOf(1);
  const PlaneThermalMap& on_floor = *model.MapOf(2);
  std::uint32_t wall_points = 0;
  for (const ThermalCell& cell : on_wall.cells) {
    wall_points += cell.count;
    if (cell.count > 0) {
      EXPECT_FLOAT_EQ(cell.mean_c, 20.0f);
    }
  }
  std::uint32_t floor_points = 0;
  for (const ThermalCell& cell : on_floor.cells) floor_points += cell.count;
  EXPECT_EQ(wall_points, 1u);
  EXPECT_EQ(floor_points, 2u);
}

TEST(ThermalVoxels, TheResultDoesNotDependOnTheOrderOfScansOrPlanes) {
  const Plane wall = synthetic::WallAtX(1, 0.0, 0.0, 4.0, 2.5);
  SampleSpec a;
  a.seed = 3;
  SampleSpec b;
  b.seed = 4;
  const ThermalPoints first = SamplePlane(wall, Stratified, a);
  const ThermalPoints second = SamplePlane(wall, Stratified, b);
  ThermalVoxelModel forward;
  forward.SetPlanes({wall});
  forward.AddScan(1, first);
  forward.AddScan(2, second);
  ThermalVoxelModel backward;
  backward.AddScan(2, second);
  backward.AddScan(1, first);
  backward.SetPlanes({wall});  // planes after the scans: every scan is re-binned
  const auto& x = forward.Maps().front().cells;
  const auto& y = backward.Maps().front().cells;
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(x[i].mean_c, y[i].mean_c);
    ASSERT_EQ(x[i].spread_k, y[i].spread_k);
    ASSERT_EQ(x[i].count, y[i].count);
  }
}

TEST(ThermalVoxels, AVoxelsMeanCountAndSpreadAreOverEveryScansPoints) {
  const Plane wall = synthetic::WallAtX(1, 0.0, 0.0, 4.0, 2.5);
  ThermalVoxelModel model;
  model.SetPlanes({wall});
  const auto points = [](std::vector<std::pair<float, float>> temperatures_and_weights) {
    ThermalPoints scan;
    for (std::size_t i = 0; i < temperatures_and_weights.size(); ++i) {
      // All within 4 mm of one spot, a fifth of a voxel from its edges.
      scan.points_mission.emplace_back(0.01, 3.01 + 0.002 * static_cast<double>(i), 1.01);
      scan.temperature_c.push_back(temperatures_and_weights[i].first);
      scan.weight.push_back(temperatures_and_weights[i].second);
    }
    return scan;
  };
  model.AddScan(1, points({{20.0f, 1.0f}, {22.0f, 1.0f}}));
  model.AddScan(2, points({{25.0f, 2.0f}}));
  const auto only_cell = [&]() {
    const PlaneThermalMap& map = model.Maps().front();
    const ThermalCell* found = nullptr;
    int cells = 0;
    for (std::size_t i = 0; i < map.cells.size(); ++i) {
      if (map.cells[i].count == 0) continue;
      ++cells;
      found = &map.cells[i];
    }
    EXPECT_EQ(cells, 1);
    return found == nullptr ? ThermalCell{} : *found;
  };
  // Weighted: mean (20 + 22 + 2·25) / 4 = 23 °C; E[t²] − mean² = (400 + 484 + 2·625) / 4 − 529 = 4.5 K².
  ThermalCell cell = only_cell();
  EXPECT_EQ(cell.count, 3u);
  EXPECT_NEAR(cell.mean_c, 23.0, 1e-4);
  EXPECT_NEAR(cell.spread_k, std::sqrt(4.5), 1e-3);
  EXPECT_NEAR(cell.weight, 4.0, 1e-6);
  model.RemoveScan(2);
  cell = only_cell();
  EXPECT_EQ(cell.count, 2u);
  EXPECT_NEAR(cell.mean_c, 21.0, 1e-4);
  EXPECT_NEAR(cell.spread_k, 1.0, 1e-3);
}

TEST(ThermalVoxels, SettingsAreChecked) {
  EXPECT_FALSE(ThermalVoxelSettings{}.Validate());
  ThermalVoxelSettings bad;
  bad.cell_m = 0.0;
  ASSERT_TRUE(bad.Validate());
  EXPECT_NE(bad.Validate()->find("cell_m"), std::string::npos);
  bad = {};
  bad.max_plane_distance_m = std::nan("");
  EXPECT_TRUE(bad.Validate());
}

}  // namespace
}  // namespace vantage::thermal_model
