// The 360° thermal point cloud (MoPATD 58.3.2) on the simulator: a cold occluder in front of a warm wall, scanned and
// shot from one pose with the simulator's true camera as the calibration. Points the camera cannot see from its own
// centre (12 cm beside the scanner's) must get no temperature, never the occluder's; the others the true one.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <gtest/gtest.h>

#include "thermal_calibration_scene.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/thermal_model/calibration.hpp"
#include "vantage/thermal_model/thermal_cloud.hpp"

namespace vantage::thermal_model {
namespace {

constexpr double kRoomK = 293.15, kWarmWallK = 303.15, kOccluderK = 283.15;
constexpr double kCelsius = 273.15;
constexpr double kScanStepDeg = 0.3;

// The cloud's settings for this scan's step (the z-buffer's splats).
ThermalCloudSettings CloudSettings() {
  ThermalCloudSettings settings;
  settings.scan_step_deg = kScanStepDeg;
  return settings;
}

// The narrow room (3 × 3 m) at 20 °C, its +x wall at 30 °C, a 10 °C box standing 0.5 m in front of that wall.
sim::World OccluderScene() {
  sim::World world = sim::MakeWorld("narrow", 1);
  world.thermal = sim::UniformThermalField(world.mesh, kRoomK);
  for (std::size_t t = 0; t < world.mesh.triangle_count(); ++t) {
    const auto& corner = world.mesh.triangles[t];
    const Eigen::Vector3d a = world.mesh.vertices[corner[0]], b = world.mesh.vertices[corner[1]],
                          c = world.mesh.vertices[corner[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();  // the exposed side
    if (normal.x() < -0.99 && (a.x() + b.x() + c.x()) / 3.0 > 2.9)
      world.thermal.base_k[t] = static_cast<float>(kWarmWallK);
  }
  testing::AddBox(world, {2.3, 1.3, 0.9}, {2.5, 1.7, 1.9}, kOccluderK);
  return world;
}

// One simulated scan with, per point, the truth: the surface temperature where the scanner's ray hit, the surface's
// normal, and per shot whether the camera's own ray to that spot is blocked.
struct Scene {
  sim::World world = OccluderScene();
  sim::RayCaster caster{world.mesh};
  Eigen::Isometry3d scanner_pose = PlanarPose(1.5, 1.5, 0.0) * Eigen::Translation3d(0, 0, 1.4);
  sim::SimThermalCameraSettings camera_settings;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> true_k;
  std::vector<Eigen::Vector3f> normals;
  std::vector<bool> on_occluder;

  Scene() {
    sim::SimScanner scanner(
        caster, [] { return Eigen::Isometry3d::Identity(); }, 3);
    points = scanner.CaptureAt(scanner_pose, testing::CoarseScan(kScanStepDeg, -50, 50)).points.points;
    for (const Eigen::Vector3d& point : points) {
      const Eigen::Vector3d origin = scanner_pose.translation(), direction = scanner_pose.linear() * point.normalized();
      const sim::RayHit hit = caster.Cast(origin, direction, 100.0);
      const Eigen::Vector3d spot = origin + hit.distance_m * direction;
      true_k.push_back(hit.hit ? world.thermal.TemperatureK(world.mesh, hit.triangle, spot) : 0.0);
      normals.push_back((scanner_pose.linear().transpose() * hit.normal).cast<float>());
      on_occluder.push_back(hit.hit && std::abs(true_k.back() - kOccluderK) < 1e-3);
    }
  }

  ThermalShot Shoot(double pan_deg, double tilt_deg) const {
    sim::SimThermalCamera camera(
        world, caster, [&] { return scanner_pose; }, 17 + static_cast<std::uint64_t>(pan_deg + 360), camera_settings);
    return testing::ToShot(camera.Shoot(pan_deg, tilt_deg));
  }

  // True when the point is inside the shot's frame and the camera's ray to it hits something else first.
  bool HiddenFromCamera(std::size_t i, double pan_deg, double tilt_deg) const {
    const Eigen::Isometry3d camera = scanner_pose * sim::CameraPoseInScanner(camera_settings, pan_deg, tilt_deg);
    const Eigen::Vector3d spot = scanner_pose * points[i];
    const Eigen::Vector3d optical = camera.inverse() * spot;
    const drivers::CameraIntrinsics k = sim::NominalIntrinsics(camera_settings);
    const double u = k.fx_px * optical.x() / optical.z() + k.cx_px, v = k.fy_px * optical.y() / optical.z() + k.cy_px;
    if (optical.z() <= 0 || u < 2 || v < 2 || u > camera_settings.width_px - 2 || v > camera_settings.height_px - 2)
      return false;
    const Eigen::Vector3d to_spot = spot - camera.translation();
    const sim::RayHit hit = caster.Cast(camera.translation(), to_spot.normalized(), 100.0);
    return hit.hit && hit.distance_m < to_spot.norm() - 0.05;
  }
};

const Scene& TheScene() {
  static const Scene scene;  // one scan for all tests of this file (a second of ray casting)
  return scene;
}

TEST(ThermalCloudOcclusion, NoPointBehindTheOccluderTakesItsTemperature) {
  const Scene& scene = TheScene();
  const ThermalShot shot = scene.Shoot(0.0, 0.0);
  const CameraCalibration calibration = testing::TrueCalibration(scene.camera_settings);
  const PointTemperatures result =
      TemperaturesOfScan(scene.points, {shot}, calibration, CloudSettings(), scene.normals);

  // The parallax strips: warm-wall points the scanner saw past the occluder's edge but the camera cannot. Where each
  // projects, the shot reads the occluder, so a plain projection would give them its temperature.
  const Eigen::Matrix<double, 3, 4> projection = calibration.projection;
  std::size_t hidden = 0, hidden_with_temperature = 0, hidden_reading_cold = 0, hidden_taking_cold = 0;
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    if (std::abs(scene.true_k[i] - kWarmWallK) > 1e-3 || !scene.HiddenFromCamera(i, 0.0, 0.0)) continue;
    ++hidden;
    const Eigen::Vector3d image = projection * scene.points[i].homogeneous();
    const int u = static_cast<int>(image.x() / image.z()), v = static_cast<int>(image.y() / image.z());
    hidden_reading_cold += shot.At(u, v) < kOccluderK + 5.0;
    if (std::isnan(result.celsius[i])) continue;
    ++hidden_with_temperature;
    hidden_taking_cold += result.celsius[i] + kCelsius < kWarmWallK - 5.0;
  }
  std::printf(
      "%zu warm-wall points hidden from the camera by the occluder, %zu of them under its image, %zu with a "
      "temperature, %zu taking the occluder's\n",
      hidden, hidden_reading_cold, hidden_with_temperature, hidden_taking_cold);
  ASSERT_GT(hidden, 800u) << "the scene must have a parallax strip";
  EXPECT_GT(hidden_reading_cold, hidden * 9 / 10);
  EXPECT_EQ(hidden_taking_cold, 0u);
  EXPECT_EQ(hidden_with_temperature, 0u);

  // The occluder itself and the wall around it have their own temperatures.
  std::size_t occluder = 0, occluder_right = 0;
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    if (!scene.on_occluder[i] || std::isnan(result.celsius[i])) continue;
    ++occluder;
    occluder_right += std::abs(result.celsius[i] + kCelsius - kOccluderK) < 1.0;
  }
  EXPECT_GT(occluder, 5000u);
  EXPECT_GT(occluder_right, occluder * 98 / 100);  // a few straddle its edges against the wall
}

TEST(ThermalCloudOcclusion, TemperaturesMatchTheTruthAndCoverWhatTheCameraSees) {
  const Scene& scene = TheScene();
  const std::vector<std::pair<double, double>> views = {{0, 0}, {40, 0}, {-40, 0}, {0, -30}};
  std::vector<ThermalShot> shots;
  for (const auto& [pan, tilt] : views) shots.push_back(scene.Shoot(pan, tilt));
  const PointTemperatures result = TemperaturesOfScan(
      scene.points, shots, testing::TrueCalibration(scene.camera_settings), CloudSettings(), scene.normals);

  std::vector<double> errors;
  std::size_t seen_by_a_camera = 0, seen_with_temperature = 0;
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    if (!std::isnan(result.celsius[i])) errors.push_back(std::abs(result.celsius[i] + kCelsius - scene.true_k[i]));
    // Inside some shot's frame (away from its border) and not hidden in it.
    bool seen = false;
    for (const auto& [pan, tilt] : views) {
      const Eigen::Matrix3d head = HeadFromScanner(pan, tilt);
      const Projected p = Project(testing::TrueProjection(scene.camera_settings), head * scene.points[i]);
      const bool framed = p.depth_m > 0.3 && p.pixel_px.x() > 3 && p.pixel_px.y() > 3 &&
                          p.pixel_px.x() < scene.camera_settings.width_px - 3 &&
                          p.pixel_px.y() < scene.camera_settings.height_px - 3;
      if (framed && !scene.HiddenFromCamera(i, pan, tilt)) seen = true;
    }
    seen_by_a_camera += seen;
    seen_with_temperature += seen && !std::isnan(result.celsius[i]);
  }
  ASSERT_FALSE(errors.empty());
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
  const double coverage = static_cast<double>(seen_with_temperature) / static_cast<double>(seen_by_a_camera);
  std::printf(
      "%zu points, %zu with a temperature: error median %.3f K, p95 %.3f K, max %.2f K; %.1f %% of the %zu "
      "points a camera sees have one\n",
      scene.points.size(), errors.size(), median, p95, errors.back(), 100 * coverage, seen_by_a_camera);
  EXPECT_LE(median, 0.3);
  EXPECT_LE(p95, 1.0);
  EXPECT_GE(coverage, 0.95);
}

TEST(ThermalCloudOcclusion, ShotsAreFusedByViewingAngleAndDistance) {
  const Scene& scene = TheScene();
  // Two overlapping shots, the second lower (it sees the floor at a grazing angle) and read 2 K too warm: each point's
  // weight in a shot must be cos(viewing angle) / (1 + (depth / 5 m)²), from the true camera pose and normal, and
  // where both shots see a point the result their weighted mix.
  const ThermalShot level = scene.Shoot(0.0, 0.0);
  ThermalShot low = scene.Shoot(30.0, -20.0);
  for (float& kelvin : low.kelvin) kelvin += 2.0f;
  const CameraCalibration calibration = testing::TrueCalibration(scene.camera_settings);
  const ThermalCloudSettings settings = CloudSettings();
  const PointTemperatures alone_level = TemperaturesOfScan(scene.points, {level}, calibration, settings, scene.normals);
  const PointTemperatures alone_low = TemperaturesOfScan(scene.points, {low}, calibration, settings, scene.normals);
  const PointTemperatures both = TemperaturesOfScan(scene.points, {level, low}, calibration, settings, scene.normals);

  const auto expected_weight = [&](std::size_t i, double pan, double tilt) {
    const Eigen::Isometry3d camera = sim::CameraPoseInScanner(scene.camera_settings, pan, tilt);
    const Eigen::Vector3d ray = scene.points[i] - camera.translation();
    const double cos_view = std::abs(scene.normals[i].cast<double>().dot(ray.normalized()));
    const double depth = ray.dot(camera.linear().col(2)) / settings.reference_distance_m;
    return cos_view / (1.0 + depth * depth);
  };
  std::size_t weighed = 0, weighed_right = 0, overlap = 0, mixed_right = 0;
  double lightest = 1e9, heaviest = 0.0;
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    const bool in_level = !std::isnan(alone_level.celsius[i]), in_low = !std::isnan(alone_low.celsius[i]);
    const double w_level = expected_weight(i, 0.0, 0.0), w_low = expected_weight(i, 30.0, -20.0);
    for (const auto& [seen, got, expected] :
         {std::tuple{in_level, alone_level.weight[i], w_level}, std::tuple{in_low, alone_low.weight[i], w_low}}) {
      if (!seen) continue;
      ++weighed;
      weighed_right += std::abs(got - expected) < 1e-3 * expected;
      lightest = std::min(lightest, expected);
      heaviest = std::max(heaviest, expected);
    }
    if (!in_level || !in_low) {
      // Seen by one shot only: the fused run gives that shot's reading.
      const float only = in_level ? alone_level.celsius[i] : alone_low.celsius[i];
      if (in_level || in_low) {
        EXPECT_NEAR(both.celsius[i], only, 1e-3);
      }
      continue;
    }
    ++overlap;
    const double expected = (w_level * alone_level.celsius[i] + w_low * alone_low.celsius[i]) / (w_level + w_low);
    mixed_right += std::abs(both.celsius[i] - expected) < 1e-3;
    EXPECT_NEAR(both.weight[i], w_level + w_low, 1e-3 * (w_level + w_low));
  }
  std::printf(
      "%zu shot readings weighed as expected out of %zu (weights %.3f .. %.3f); %zu points in both shots, "
      "%zu fused as expected\n",
      weighed_right, weighed, lightest, heaviest, overlap, mixed_right);
  ASSERT_GT(overlap, 1500u);
  EXPECT_EQ(weighed_right, weighed);
  EXPECT_EQ(mixed_right, overlap);
  EXPECT_GT(heaviest, 2.0 * lightest) << "the shots must see points at different angles";
}

TEST(ThermalCloudOcclusion, BadInputIsRefused) {
  CameraCalibration calibration = testing::TrueCalibration(sim::SimThermalCameraSettings{});
  ThermalShot small;
  small.width_px = small.height_px = 4;
  small.kelvin.assign(16, 290.0f);
  EXPECT_THROW(TemperaturesOfScan({{2, 0, 0}}, {small}, calibration), std::invalid_argument);
  EXPECT_THROW(TemperaturesOfScan({{2, 0, 0}}, {}, calibration, {}, {{1, 0, 0}, {1, 0, 0}}), std::invalid_argument);
  ThermalCloudSettings settings;
  settings.max_depth_m = 0.1;
  EXPECT_THROW(TemperaturesOfScan({{2, 0, 0}}, {}, calibration, settings), std::invalid_argument);
}

}  // namespace
}  // namespace vantage::thermal_model
