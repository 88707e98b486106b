#include <gtest/gtest.h>

#include "eval/errors.hpp"
#include "eval/report.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::eval {
namespace {

TEST(RegistrationErrors, FirstScanFixesTheMissionFrame) {
  // The mission frame is the world turned by 30° and shifted; estimates are exact but for scan 3, which is off by
  // 5 cm along the mission x axis and 0.5° in yaw.
  const Eigen::Isometry3d world_from_mission = PlanarPose(2.0, -1.0, 0.5236, 0.1);
  const Eigen::Isometry3d true1 = PlanarPose(1.0, 1.0, 0.2, 1.4), true2 = PlanarPose(4.0, 2.0, 1.0, 1.4),
                          true3 = PlanarPose(6.0, 1.5, -0.4, 1.4);
  const Eigen::Isometry3d mission_from_world = world_from_mission.inverse();
  const Eigen::Isometry3d off = PlanarPose(0.05, 0.0, 0.5 * M_PI / 180.0);
  std::vector<ScanPoses> scans = {{3, off * mission_from_world * true3, true3},
                                  {1, mission_from_world * true1, true1},
                                  {2, mission_from_world * true2, true2}};
  const RegistrationErrors errors = ComputeRegistrationErrors(scans);
  ASSERT_EQ(errors.per_scan.size(), 3u);
  EXPECT_NEAR(TranslationDistance(errors.world_from_mission, world_from_mission), 0.0, 1e-12);
  EXPECT_EQ(errors.per_scan[0].sequence, 1u);
  EXPECT_NEAR(errors.per_scan[0].translation_m, 0.0, 1e-12);
  EXPECT_NEAR(errors.per_scan[1].translation_m, 0.0, 1e-12);
  // off · M⁻¹ · T: the 0.5° turn about the mission origin also moves the scanner by |p| · angle.
  const Eigen::Vector3d p = (mission_from_world * true3).translation();
  const Eigen::Vector3d moved = (off * mission_from_world * true3).translation();
  EXPECT_NEAR(errors.per_scan[2].translation_m, (moved - p).norm(), 1e-12);
  EXPECT_NEAR(errors.per_scan[2].rotation_deg, 0.5, 1e-9);
  EXPECT_NEAR(errors.max_rotation_deg, 0.5, 1e-9);
  EXPECT_NEAR(errors.max_translation_m, errors.per_scan[2].translation_m, 1e-15);
}

TEST(RegistrationErrors, PureTranslationError) {
  const Eigen::Isometry3d t1 = PlanarPose(0, 0, 0, 1.4), t2 = PlanarPose(3, 0, 0, 1.4);
  const RegistrationErrors errors =
      ComputeRegistrationErrors({{1, PlanarPose(0, 0, 0, 0), t1}, {2, PlanarPose(3.0, 0.004, 0, 0), t2}});
  EXPECT_NEAR(errors.per_scan[1].translation_m, 0.004, 1e-12);
  EXPECT_NEAR(errors.per_scan[1].rotation_deg, 0.0, 1e-9);
  EXPECT_TRUE(ComputeRegistrationErrors({}).per_scan.empty());
}

TEST(Report, CsvHasTheAgreedHeader) {
  ScanRow row;
  row.sequence = 1;
  row.registered = true;
  const std::string csv = ScansCsv({row});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "scan,est_x,est_y,est_z,est_qw,est_qx,est_qy,est_qz,true_x,true_y,true_z,true_qw,true_qx,true_qy,true_qz");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1), "1,0,0,0,1,0,0,0,0,0,0,1,0,0,0\n");
}

}  // namespace
}  // namespace vantage::eval
