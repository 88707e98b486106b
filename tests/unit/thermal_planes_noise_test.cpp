// A noisy plane with 20 % outliers: rays that return from anywhere short of the surface (dust, mixed pixels) do not
// tilt, shift or split it, and make no planes of their own.

#include <gtest/gtest.h>

#include "thermal_planes_scenes.hpp"
#include "vantage/thermal_model/plane_map.hpp"

namespace vantage::thermal_model {
namespace {

TEST(ThermalPlanesNoise, ANoisyPlaneWith20PercentOutliersIsOnePlaneWithinMillimetres) {
  test::Scene scene;
  const int floor = scene.AddPlane(PlaneLabel::kFloor, {0, 0, 1}, "floor");
  scene.AddAxisRectangle(floor, 2, 0.0, {-3.0, -3.0}, {3.0, 3.0});
  test::ScannerSettings scanner;
  scanner.noise_m = 0.003;
  scanner.outlier_share = 0.2;
  const std::vector<Eigen::Isometry3d> poses = {test::ScannerPose(0.3, -0.2, 1.5, 0.0)};
  PlaneMap map;
  map.AddScan("noisy", poses[0], test::ScanScene(scene, poses[0], scanner));
  const std::vector<Plane>& planes = map.Planes();
  ASSERT_EQ(planes.size(), 1U) << test::Describe(planes);
  const test::VisiblePart visible = test::Visible(scene, floor, poses, scanner);
  const test::PlaneIndexes indexes = test::Indexes(planes[0], {0, 0, 1}, visible.centre);
  EXPECT_LE(indexes.dc_m, 0.03);
  EXPECT_LE(indexes.dv_m, 0.01);
  EXPECT_LE(indexes.angle_deg, 0.2);
  EXPECT_NEAR(planes[0].offset_m, 0.0, 0.003);
  EXPECT_NEAR(planes[0].area_m2, visible.area_m2, 0.05 * visible.area_m2);
  EXPECT_EQ(planes[0].label, PlaneLabel::kFloor);
  EXPECT_LT(planes[0].rmse_m, 0.01);
}

}  // namespace
}  // namespace vantage::thermal_model
