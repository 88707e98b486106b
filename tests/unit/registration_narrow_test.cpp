// The lidar-degraded `narrow` room (3 × 3 × 3 m, four bare walls): scans chained through the room, each registered
// against the map of the earlier ones, from a drifted odometry prior by ICP and from an IMU-integrated guess by NDT.
// The IMU is the simulator's (sim/sim_imu: per-unit bias, white noise) riding the true motion between the scans,
// integrated as the robot's agent does it (agent/imu_leg): biases from a minute at rest, then the leg.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "agent/imu_leg.hpp"
#include "sim/base/motion.hpp"
#include "sim/sensors/sim_imu.hpp"
#include "support/registration_sim_sequence.hpp"
#include "vantage/geometry/imu_integration.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/registration/combined_map.hpp"
#include "vantage/registration/register_scan.hpp"

namespace vantage::registration {
namespace {

struct Chain {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<RegistrationQuality> quality;
  double largest_m = 0.0, largest_deg = 0.0;
};

enum class Prior { kOdometry, kImu };

drivers::Waypoint PlanarOf(const Eigen::Isometry3d& pose) {
  return {pose.translation().x(), pose.translation().y(), YawOf(pose)};
}

// The scanner's motion from `from` to `to` as the simulated IMU on the base measures it: a minute at rest (the scan
// at `from`), then the drive, at 0.4 m/s and 30 °/s mean rates.
Eigen::Isometry3d ImuMotion(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, std::uint64_t seed) {
  constexpr double kRestS = 60.0;
  const drivers::Waypoint start = PlanarOf(from), end = PlanarOf(to);
  const double turn_rad = std::abs(std::remainder(end.yaw_rad - start.yaw_rad, 2 * M_PI));
  const double duration_s =
      2.0 * std::max({std::hypot(end.x - start.x, end.y - start.y) / 0.4, turn_rad / (30.0 * M_PI / 180.0), 1.0});
  sim::MotionTimeline timeline(start);
  timeline.Add({kRestS, duration_s, start, end});
  sim::SimImu imu([&timeline](double t) { return timeline.At(t); }, seed);
  const std::vector<ImuReading> at_rest = agent::ToReadings(imu.ReadUntil(kRestS));
  const std::vector<ImuReading> leg = agent::ToReadings(imu.ReadUntil(kRestS + duration_s + 1.0));
  return IntegrateLeg(leg, from, EstimateBiasAtRest(at_rest, from.linear()));
}

class NarrowRoom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    settings_ = new testing::SimSequenceSettings;
    settings_->world = "narrow";
    settings_->scans = 3;
    settings_->spacing_m = 0.6;
    settings_->wall_clearance_m = 0.2;
    settings_->scan.horizontal_step_deg = 1.0;
    settings_->scan.vertical_step_deg = 1.0;
    const sim::World world = sim::MakeWorld(settings_->world, settings_->world_seed);
    const sim::RayCaster caster(world.mesh);
    scans_ = new std::vector<testing::SimScan>(testing::MakeSimSequence(world, caster, *settings_));
  }
  static void TearDownTestSuite() {
    delete scans_;
    delete settings_;
  }

  // Each scan against the map of the earlier ones, committed at its registered pose (the first at its true pose).
  static Chain Register(RegistrationMethod method, Prior prior, double odometry_m, double odometry_deg) {
    const std::vector<testing::SimScan>& scans = *scans_;
    RegistrationSettings settings;
    settings.method = method;
    Chain chain;
    CombinedMap map;
    map.Put("0", Preprocess(scans[0].points, settings.preprocess), scans[0].truth);
    chain.poses.push_back(scans[0].truth);
    chain.quality.emplace_back();
    std::mt19937_64 random(7);
    for (std::size_t i = 1; i < scans.size(); ++i) {
      Eigen::Isometry3d guess;
      if (prior == Prior::kOdometry) {
        guess = testing::WithOdometryError(scans[i].truth, odometry_m, odometry_deg, random);
      } else {
        guess = chain.poses.back() * ImuMotion(scans[i - 1].truth, scans[i].truth, 40 + i);
      }
      const RegistrationResult result =
          RegisterScan({scans[i].points, false, guess, scans[i].truth.translation().z()}, map, {}, settings);
      std::printf("  scan %zu: guess %.0f mm %.2f deg -> %.3f mm %.4f deg, %s %s\n", i,
                  TranslationDistance(guess, scans[i].truth) * 1000, RotationAngleDeg(guess, scans[i].truth),
                  TranslationDistance(result.pose, scans[i].truth) * 1000,
                  RotationAngleDeg(result.pose, scans[i].truth), result.quality.passed ? "passed" : "failed",
                  result.quality.reason.c_str());
      map.Put(std::to_string(i), result.preprocessed, result.pose);
      chain.poses.push_back(result.pose);
      chain.quality.push_back(result.quality);
      chain.largest_m = std::max(chain.largest_m, TranslationDistance(result.pose, scans[i].truth));
      chain.largest_deg = std::max(chain.largest_deg, RotationAngleDeg(result.pose, scans[i].truth));
    }
    return chain;
  }

  static testing::SimSequenceSettings* settings_;
  static std::vector<testing::SimScan>* scans_;
};
testing::SimSequenceSettings* NarrowRoom::settings_ = nullptr;
std::vector<testing::SimScan>* NarrowRoom::scans_ = nullptr;

// The room is four-fold symmetric to the lidar (bare walls, a flush closed door): a heading error past 45° puts every
// wall on its neighbour, and the registration "succeeds" there, with a perfect fit a quarter turn off. A base turning
// on the spot in a tight room slips by that much; the gyro keeps heading to a tenth of a degree. So ICP from the
// drifted odometry maps the room wrongly while NDT from the IMU-integrated guess maps it — and the controls show
// honestly that the IMU guess is what does it: NDT from the same odometry fails the same way, ICP from the IMU guess
// maps it too. The fit a quarter turn off is perfect, so only its distance from the prior gives it away: the gate
// rejects it (the mission rescans instead of merging it).
TEST_F(NarrowRoom, IcpFromDriftedOdometryTakesTheWrongWallWhereNdtFromTheImuMapsIt) {
  ASSERT_GE(scans_->size(), 3u);
  const double drift_m = 0.3, drift_deg = 50.0;
  std::printf("ICP, odometry prior %.1f m / %.0f deg:\n", drift_m, drift_deg);
  const Chain icp_odometry = Register(RegistrationMethod::kIcp, Prior::kOdometry, drift_m, drift_deg);
  std::printf("NDT, IMU prior:\n");
  const Chain ndt_imu = Register(RegistrationMethod::kNdt, Prior::kImu, 0.0, 0.0);
  std::printf("control: NDT, odometry prior:\n");
  const Chain ndt_odometry = Register(RegistrationMethod::kNdt, Prior::kOdometry, drift_m, drift_deg);
  std::printf("control: ICP, IMU prior:\n");
  const Chain icp_imu = Register(RegistrationMethod::kIcp, Prior::kImu, 0.0, 0.0);
  std::printf(
      "largest error: ICP+odometry %.1f mm %.2f deg; NDT+IMU %.3f mm %.4f deg; NDT+odometry %.1f mm %.2f deg; "
      "ICP+IMU %.3f mm %.4f deg\n",
      icp_odometry.largest_m * 1000, icp_odometry.largest_deg, ndt_imu.largest_m * 1000, ndt_imu.largest_deg,
      ndt_odometry.largest_m * 1000, ndt_odometry.largest_deg, icp_imu.largest_m * 1000, icp_imu.largest_deg);

  EXPECT_GT(icp_odometry.largest_deg, 45.0);
  EXPECT_GT(icp_odometry.largest_m, 0.5);
  for (std::size_t i = 1; i < scans_->size(); ++i) {
    if (RotationAngleDeg(icp_odometry.poses[i], (*scans_)[i].truth) > 45.0) {
      EXPECT_FALSE(icp_odometry.quality[i].passed) << "scan " << i << " merged a quarter turn off";
      EXPECT_NE(icp_odometry.quality[i].reason.find("away from its prior"), std::string::npos)
          << icp_odometry.quality[i].reason;
    }
  }
  for (std::size_t i = 1; i < scans_->size(); ++i) {
    EXPECT_LE(TranslationDistance(ndt_imu.poses[i], (*scans_)[i].truth), 0.005) << "scan " << i;
    EXPECT_LE(RotationAngleDeg(ndt_imu.poses[i], (*scans_)[i].truth), 0.05) << "scan " << i;
    EXPECT_TRUE(ndt_imu.quality[i].passed) << "scan " << i << ": " << ndt_imu.quality[i].reason;
  }
  EXPECT_GT(ndt_odometry.largest_deg, 45.0);
  EXPECT_LE(icp_imu.largest_m, 0.005);
}

}  // namespace
}  // namespace vantage::registration
