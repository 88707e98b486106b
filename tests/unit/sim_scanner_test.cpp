#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "drivers/scan_presets.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::sim {
namespace {

drivers::ScanSettings CoarseSettings() {
  drivers::ScanSettings settings;
  settings.horizontal_step_deg = 1.0;
  settings.vertical_step_deg = 1.0;
  return settings;
}

TEST(SimScanner, SameSeedAndPoseGiveIdenticalScans) {
  const World world = MakeTwoRooms(4);
  const RayCaster caster(world.mesh);
  const Eigen::Isometry3d base = PlanarPose(2.0, 2.5, 0.3);
  SimScanner first(
      caster, [&] { return base; }, 42),
      second(
          caster, [&] { return base; }, 42);
  SimScanner other(
      caster, [&] { return base; }, 43);
  const auto a = first.Capture(CoarseSettings()), b = second.Capture(CoarseSettings());
  const auto c = other.Capture(CoarseSettings());
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(a.points.points, b.points.points);
  EXPECT_EQ(a.points.intensities, b.points.intensities);
  EXPECT_NE(a.points.points, c.points.points);
  ASSERT_TRUE(a.true_pose_world.has_value());
  EXPECT_NEAR(a.true_pose_world->translation().z(), 1.4, 1e-12);
}

TEST(SimScanner, PointsLieOnTheWorldWithMillimetreNoise) {
  const World world = MakeTwoRooms(4);
  const RayCaster caster(world.mesh);
  SimScanner scanner(
      caster, [] { return PlanarPose(3.0, 2.0, 0.0); }, 1);
  const auto scan = scanner.Capture(CoarseSettings());
  // 360 azimuths × 151 elevations, all inside the closed rooms and beyond the minimum range.
  EXPECT_EQ(scan.points.size(), 360u * 151u);
  // Re-cast each point's direction from the true pose: the measured range differs by the noise only.
  double sum_squared = 0;
  for (std::size_t i = 0; i < scan.points.size(); i += 17) {
    const Eigen::Vector3d& local = scan.points.points[i];
    const Eigen::Vector3d direction = scan.true_pose_world->rotation() * local.normalized();
    const RayHit hit = caster.Cast(scan.true_pose_world->translation(), direction, 70.0);
    ASSERT_TRUE(hit.hit);
    const double error = local.norm() - hit.distance_m;
    EXPECT_LT(std::abs(error), 0.006);
    sum_squared += error * error;
  }
  const double rms = std::sqrt(sum_squared / (static_cast<double>(scan.points.size()) / 17.0));
  EXPECT_NEAR(rms, 0.001, 0.0003);
  for (float intensity : scan.points.intensities) {
    EXPECT_GE(intensity, 0.0f);
    EXPECT_LE(intensity, 1.0f);
  }
}

TEST(SimScanner, NarrowFieldOfViewLooksUpOnly) {
  const World world = MakeTwoRooms(4);
  const RayCaster caster(world.mesh);
  SimScanner scanner(
      caster, [] { return PlanarPose(3.0, 2.0, 0.0); }, 1);
  drivers::ScanSettings settings = CoarseSettings();
  settings.fov_min_deg = 30;
  const auto scan = scanner.Capture(settings);
  // 360 azimuths × the 61 elevations from 30° to 90°: every ray meets a wall or the ceiling of the closed room.
  ASSERT_EQ(scan.points.size(), 360u * 61u);
  constexpr double kRoomHeightM = 3.0;
  const double lowest_sine = std::sin(30.0 * std::numbers::pi / 180.0);
  std::size_t on_ceiling = 0;
  for (const auto& point : scan.points.points) {
    EXPECT_GE(point.z() / point.norm(), lowest_sine - 1e-9);
    const Eigen::Vector3d world_point = *scan.true_pose_world * point;
    if (world_point.z() > kRoomHeightM - 0.01) ++on_ceiling;
  }
  // Looking up, most of the rays reach the ceiling rather than a wall.
  EXPECT_GT(on_ceiling, scan.points.size() / 2);
}

TEST(ScanPresets, StepsPointCountsAndDurationsFollowTheFaro) {
  using drivers::ResolutionPreset;
  EXPECT_DOUBLE_EQ(drivers::PresetStepDeg(ResolutionPreset::kOneThirtySecond), 0.28125);
  EXPECT_DOUBLE_EQ(drivers::PresetStepDeg(ResolutionPreset::kOneSixteenth), 0.140625);
  EXPECT_DOUBLE_EQ(drivers::PresetStepDeg(ResolutionPreset::kOneEighth), 0.0703125);
  const auto at = [](ResolutionPreset preset) { return drivers::WithPreset(drivers::ScanSettings{}, preset); };
  // 360° and −60…90° at 1/16: 2560 × 1067 directions, close to BIMBot's 40.7 M points in 16 scans.
  EXPECT_EQ(SweepDirections(at(ResolutionPreset::kOneSixteenth)).size(), 2560u * 1067u);
  EXPECT_EQ(SweepDirections(at(ResolutionPreset::kOneThirtySecond)).size(), 1280u * 534u);
  EXPECT_NEAR(drivers::ScanDurationS(at(ResolutionPreset::kOneThirtySecond)), 30.0, 1e-9);
  EXPECT_NEAR(drivers::ScanDurationS(at(ResolutionPreset::kOneSixteenth)), 60.0, 1e-9);
  EXPECT_NEAR(drivers::ScanDurationS(at(ResolutionPreset::kOneEighth)), 180.0, 1e-9);
  EXPECT_EQ(drivers::ParsePreset("1/8"), ResolutionPreset::kOneEighth);
  EXPECT_THROW(drivers::ParsePreset("1/7"), std::invalid_argument);
}

TEST(SimScanner, IntensityIsReflectanceTimesIncidenceTimesRangeFalloff) {
  TriangleMesh mesh;
  AddQuad(mesh, {4, 20, -20}, {0, -40, 0}, {0, 0, 40}, SurfaceClass::kWall);  // x = 4, facing the scanner
  const RayCaster caster(mesh);
  const SimScannerSettings defaults;
  SimScanner scanner(
      caster, [] { return Eigen::Isometry3d::Identity(); }, 3);
  drivers::ScanSettings settings = CoarseSettings();
  settings.horizontal_step_deg = 5.0;
  settings.scanner_height_m = 0.0;
  const auto scan = scanner.Capture(settings);
  ASSERT_GT(scan.points.size(), 100u);
  EXPECT_NEAR(scan.duration_s, drivers::ScanDurationS(settings), 1e-12);
  float straight = 0, slanted = 1;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const Eigen::Vector3d& p = scan.points.points[i];
    const double range = p.norm(), incidence_cos = std::abs(p.x()) / range;
    const double relative = range / defaults.intensity_falloff_m;
    EXPECT_NEAR(scan.points.intensities[i], 0.75 * incidence_cos / (1 + relative * relative), 2e-4);
    if (range < 4.01) straight = scan.points.intensities[i];
    if (range > 20) slanted = std::min(slanted, scan.points.intensities[i]);
  }
  EXPECT_GT(straight, 0.7f);
  EXPECT_LT(slanted, 0.1f);
}

TEST(SimScanner, SameScanWhateverTheNumberOfThreads) {
  const World world = MakeWorld("lab", 1);
  const RayCaster caster(world.mesh);
  const Eigen::Isometry3d base = PlanarPose(world.default_start.x, world.default_start.y, 0.4);
  drivers::Scan serial, parallel;
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    SimScanner scanner(
        caster, [&] { return base; }, 9);
    serial = scanner.Capture(CoarseSettings());
  }
  SimScanner scanner(
      caster, [&] { return base; }, 9);
  parallel = scanner.Capture(CoarseSettings());
  ASSERT_GT(serial.points.size(), 50000u);
  EXPECT_EQ(serial.points.points, parallel.points.points);
  EXPECT_EQ(serial.points.intensities, parallel.points.intensities);
}

}  // namespace
}  // namespace vantage::sim
