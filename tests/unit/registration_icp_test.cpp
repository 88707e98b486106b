// ICP's normal equations and its settings.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "registration_test_world.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/registration/icp.hpp"

namespace vantage::registration {
namespace {

TEST_F(RoomRegistration, ParallelNormalEquationsMatchSerial) {
  const MapCrop crop = map_->Crop(pose_b_.translation(), 20.0);
  const IcpTarget target(crop.points, crop.normals, map_->settings().voxel_m, {}, /*normals_face_scanners=*/true);
  const PointCloud source = VoxelDownsample(Preprocess(*scan_b_), 0.05);
  const Eigen::Isometry3d pose = Perturbed(pose_b_, {0.05, 0.02, 0.0}, 1.0);
  for (IcpMetric metric : {IcpMetric::kPointToPlane, IcpMetric::kPointToPoint}) {
    IcpSettings settings;
    settings.metric = metric;
    const NormalEquations serial = LinearizeSerial(source.points, target, pose, 0.1, settings);
    const NormalEquations parallel = LinearizeParallel(source.points, target, pose, 0.1, settings);
    ASSERT_GT(serial.correspondences, 1000u);
    EXPECT_EQ(serial.correspondences, parallel.correspondences);
    EXPECT_LE((serial.hessian - parallel.hessian).norm(), 1e-9 * serial.hessian.norm());
    EXPECT_LE((serial.gradient - parallel.gradient).norm(), 1e-9 * serial.gradient.norm() + 1e-12);
  }
}

TEST(IcpSettings, TheDefaultsAreThePapersScheduleAndValidate) {
  const IcpSettings settings;
  EXPECT_EQ(settings.Validate(), std::nullopt);
  ASSERT_EQ(settings.stages.size(), 5u);
  const double radii_m[] = {0.3, 0.1, 0.05, 0.02, 0.01};
  const int iterations[] = {80, 50, 40, 40, 30};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(settings.stages[i].radius_m, radii_m[i]);
    EXPECT_EQ(settings.stages[i].max_iterations, iterations[i]);
  }
  // Capture stages first, then the paper's.
  const std::vector<IcpStage> schedule = StagesOf(settings);
  ASSERT_EQ(schedule.size(), 7u);
  EXPECT_EQ(schedule.front().radius_m, 1.0);
  EXPECT_EQ(schedule.back().radius_m, 0.01);
}

TEST(IcpSettings, NaNInfiniteAndOutOfRangeValuesAreNamedWithTheirRangeAndUnit) {
  IcpSettings nan_radius;
  nan_radius.stages[2].radius_m = std::nan("");
  EXPECT_EQ(nan_radius.Validate(), "stages[2].radius_m is nan; it must be a finite number above 0 and at most 10 m");
  IcpSettings infinite_voxel;
  infinite_voxel.capture_stages[1].source_voxel_m = INFINITY;
  EXPECT_EQ(infinite_voxel.Validate(),
            "capture_stages[1].source_voxel_m is inf; it must be a finite number from 0 to 2 m (0: the source as "
            "given)");
  IcpSettings no_iterations;
  no_iterations.stages[0].max_iterations = 0;
  EXPECT_EQ(no_iterations.Validate(), "stages[0].max_iterations is 0; it must be from 1 to 1000 iterations");
  IcpSettings no_stages;
  no_stages.stages.clear();
  EXPECT_EQ(no_stages.Validate(), "stages is 0; it must be from 1 to 16 stages");
}

}  // namespace
}  // namespace vantage::registration
