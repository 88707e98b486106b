// RegisterScan (BIMBot Algorithm 1) against ground truth in ray-cast rooms: accuracy, policies, the gate.

#include <chrono>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <optional>

#include "registration_test_world.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/geometry/scanner_defaults.hpp"
#include "vantage/registration/register_scan.hpp"

namespace vantage::registration {
namespace {

TEST_F(RoomRegistration, RefinesAPerturbedPriorToMillimetres) {
  const Eigen::Isometry3d prior = Perturbed(pose_b_, {0.3, -0.25, 0.05}, 5.0);
  const auto start = std::chrono::steady_clock::now();
  const RegistrationResult result = RegisterScan({*scan_b_, false, prior, 1.4}, *map_, {"a"});
  const double seconds = Seconds(start);
  const double error_m = TranslationDistance(result.pose, pose_b_);
  const double error_deg = RotationAngleDeg(result.pose, pose_b_);
  std::printf(
      "room: %zu points, error %.2f mm %.4f deg, %d iterations, %.2f s, fitness %.3f rmse %.2f mm "
      "overlap %.3f min_eig %.3g\n",
      scan_b_->size(), error_m * 1000, error_deg, result.quality.iterations, seconds, result.quality.fitness,
      result.quality.inlier_rmse_m * 1000, result.quality.overlap, result.quality.min_hessian_eigenvalue);
  const RegistrationTimings& t = result.timings;
  std::printf("room timings: preprocess %.2f s, crop %.2f s, kd-tree %.2f s, icp %.2f s, quality %.2f s\n",
              t.preprocess_s, t.crop_s, t.kdtree_s, t.icp_s, t.quality_s);
  EXPECT_LE(error_m, 0.005);
  EXPECT_LE(error_deg, 0.05);
  EXPECT_TRUE(result.quality.passed) << result.quality.reason;
  EXPECT_GT(result.quality.iterations, 0);
}

TEST_F(RoomRegistration, PointToPointPolicyAlsoConverges) {
  RegistrationSettings settings;
  settings.icp.metric = IcpMetric::kPointToPoint;
  // Point-to-point creeps along surfaces in ever smaller steps; a looser stop keeps the test fast.
  settings.icp.converged_translation_m = 1e-4;
  settings.icp.converged_rotation_rad = 1e-5;
  const Eigen::Isometry3d prior = Perturbed(pose_b_, {-0.2, 0.2, 0.0}, -3.0);
  const RegistrationResult result = RegisterScan({*scan_b_small_, false, prior, 1.4}, *map_, {"a"}, settings);
  std::printf("point-to-point: error %.2f mm %.4f deg\n", TranslationDistance(result.pose, pose_b_) * 1000,
              RotationAngleDeg(result.pose, pose_b_));
  EXPECT_LE(TranslationDistance(result.pose, pose_b_), 0.02);
  EXPECT_LE(RotationAngleDeg(result.pose, pose_b_), 0.2);
}

TEST_F(RoomRegistration, NinetyPercentOutliersFailTheGate) {
  PointCloud noisy;
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> x(-6, 6), y(-5, 5), z(-1.4, 1.6);
  std::uniform_real_distribution<double> unit(0, 1);
  // Every third point is enough: the gate's job does not depend on density, and garbage never converges early.
  for (std::size_t i = 0; i < scan_b_small_->size(); i += 3) {
    const Eigen::Vector3d& p = scan_b_small_->points[i];
    noisy.points.push_back(unit(random) < 0.9 ? Eigen::Vector3d(x(random), y(random), z(random)) : p);
  }
  const RegistrationResult result = RegisterScan({noisy, false, pose_b_, 1.4}, *map_, {"a"});
  std::printf("outliers: fitness %.3f overlap %.3f rmse %.2f mm reason: %s\n", result.quality.fitness,
              result.quality.overlap, result.quality.inlier_rmse_m * 1000, result.quality.reason.c_str());
  EXPECT_FALSE(result.quality.passed);
  EXPECT_FALSE(result.quality.reason.empty());
}

TEST_F(RoomRegistration, PlanarPriorWithoutHeightIsLiftedToTheScanner) {
  Eigen::Isometry3d prior = Perturbed(pose_b_, {0.2, 0.2, 0.0}, 2.0);
  prior.translation().z() = 0.0;  // a base odometry pose on the floor
  const RegistrationResult result = RegisterScan({*scan_b_small_, false, prior, 1.4}, *map_, {"a"});
  EXPECT_LE(TranslationDistance(result.pose, pose_b_), 0.005);
  EXPECT_TRUE(result.quality.passed) << result.quality.reason;
}

TEST(Registration, FeaturelessCorridorFailsTheGate) {
  const World corridor = Corridor();
  const Eigen::Isometry3d pose_a = PlanarPose(0.0, 0.0, 0.0, 1.4);
  const Eigen::Isometry3d pose_b = PlanarPose(3.0, 0.1, 2 * kDeg, 1.4);
  CombinedMap map;
  map.Put("a", Preprocess(ScanWorld(corridor, pose_a, 0.8, 25.0)), pose_a);
  const PointCloud scan_b = ScanWorld(corridor, pose_b, 0.8, 25.0, 5);
  const RegistrationResult result = RegisterScan({scan_b, false, Perturbed(pose_b, {0.3, 0.1, 0}, 3), 1.4}, map, {});
  std::printf("corridor: min_eig %.3g fitness %.3f reason: %s\n", result.quality.min_hessian_eigenvalue,
              result.quality.fitness, result.quality.reason.c_str());
  EXPECT_FALSE(result.quality.passed);
  EXPECT_NE(result.quality.reason.find("degenerate"), std::string::npos);
}

// Two rooms behind a 0.2 m wall with a door, mapped from the first room and the doorway. The new scan's prior in the
// second room is off by the wall's thickness toward the first, so its face of the wall lands on the first room's face:
// a nearest-neighbour match the oriented normals must refuse.
TEST(Registration, FacesOfAThinWallSeenFromOppositeRoomsAreNotMatched) {
  World rooms;
  rooms.room = {{0, 0, 0}, {10, 6, 3}};
  rooms.solids = {
      {{4.9, 0.0, 0.0}, {5.1, 2.5, 3.0}}, {{4.9, 3.5, 0.0}, {5.1, 6.0, 3.0}}, {{8.5, 4.5, 0.0}, {9.5, 5.5, 0.9}}};
  const Eigen::Isometry3d pose_a = PlanarPose(2.5, 3.0, 0.0, 1.4);
  const Eigen::Isometry3d pose_door = PlanarPose(5.0, 3.0, 0.0, 1.4);
  const Eigen::Isometry3d pose_b = PlanarPose(7.5, 2.0, 0.0, 1.4);
  CombinedMap map;
  map.Put("a", Preprocess(ScanWorld(rooms, pose_a, 0.4)), pose_a);
  map.Put("door", Preprocess(ScanWorld(rooms, pose_door, 0.4, 70.0, 3)), pose_door);
  const PointCloud scan_b = ScanWorld(rooms, pose_b, 0.4, 70.0, 5);
  const RegistrationResult result = RegisterScan({scan_b, false, Perturbed(pose_b, {-0.2, 0.05, 0}, 1), 1.4}, map, {});
  std::printf("thin wall: error %.2f mm %.4f deg, fitness %.3f, %s\n", TranslationDistance(result.pose, pose_b) * 1000,
              RotationAngleDeg(result.pose, pose_b), result.quality.fitness, result.quality.reason.c_str());
  EXPECT_LE(TranslationDistance(result.pose, pose_b), 0.005);
  EXPECT_LE(RotationAngleDeg(result.pose, pose_b), 0.05);
}

TEST(RegistrationSettings, TheDefaultsValidate) {
  EXPECT_EQ(RegistrationSettings{}.Validate(), std::nullopt);
  // No mast height unless one is given: the first scan's floor is found from the data.
  EXPECT_EQ(ScanToRegister{PointCloud{}}.scanner_height_m, 0.0);
}

TEST(RegistrationSettings, NaNInfiniteAndOutOfRangeValuesAreNamedWithTheirRangeAndUnit) {
  RegistrationSettings nan_crop;
  nan_crop.crop_radius_m = std::nan("");
  EXPECT_EQ(nan_crop.Validate(), "crop_radius_m is nan; it must be a finite number above 0 and at most 1000 m");
  RegistrationSettings infinite_range;
  infinite_range.preprocess.max_range_m = INFINITY;
  EXPECT_EQ(infinite_range.Validate(),
            "preprocess.max_range_m is inf; it must be a finite number above 0 and at most 1000 m");
  RegistrationSettings wide_turn;
  wide_turn.gate.max_prior_rotation_deg = 270.0;
  EXPECT_EQ(wide_turn.Validate(),
            "gate.max_prior_rotation_deg is 270; it must be a finite number above 0 and at most 180 deg");
  // Nested settings are named by their path.
  RegistrationSettings bad_refinement;
  bad_refinement.ndt_refinement.stages[1].radius_m = -0.02;
  EXPECT_EQ(bad_refinement.Validate(),
            "ndt_refinement.stages[1].radius_m is -0.02; it must be a finite number above 0 and at most 10 m");
}

}  // namespace
}  // namespace vantage::registration
