// Must show 3 of issue 11 in a built-in world: the three planted cases (a cold thermal bridge 0.3 × 1 m at −4 K, a
// warm radiator at +15 K, a damp patch at −1.5 K) as the side file's patches (sim::ThermalPatch) on the walls of the
// narrow room, found by the whole chain: the simulated scan, its planes (PlaneMap), two rows of simulated thermal
// shots through the true camera, the 360° thermal cloud, the voxel model and the anomaly search. The same room
// without them yields none.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "thermal_calibration_scene.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/thermal_model/anomalies.hpp"
#include "vantage/thermal_model/plane_map.hpp"
#include "vantage/thermal_model/thermal_cloud.hpp"
#include "vantage/thermal_model/thermal_voxel_model.hpp"

namespace vantage::thermal_model {
namespace {

// The narrow room (3 × 3 × 3 m) with its envelope's own thermal bridges (the joints' Gaussian lines) taken out, so
// the planted patches are its only anomalies.
sim::World NarrowRoom(const std::vector<sim::ThermalPatch>& patches) {
  sim::World world = sim::MakeWorld("narrow", 1);
  world.thermal.lines.clear();
  world.thermal.spots.clear();
  world.thermal.patches = patches;
  return world;
}

sim::ThermalPatch Patch(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double width_m, double height_m,
                        double delta_k) {
  sim::ThermalPatch patch;
  patch.centre = centre;
  patch.normal = normal;
  patch.size_m = Eigen::Vector2d(width_m, height_m);
  patch.delta_k = delta_k;
  return patch;
}

// Away from the closed door (x = 0 wall) and the room's corners.
const std::vector<sim::ThermalPatch> kPlanted = {
    Patch({1.0, 3.0, 1.5}, -Eigen::Vector3d::UnitY(), 0.3, 1.0, -4.0),  // thermal bridge
    Patch({3.0, 1.5, 0.6}, -Eigen::Vector3d::UnitX(), 1.0, 0.6, 15.0),  // radiator
    Patch({1.8, 0.0, 0.5}, Eigen::Vector3d::UnitY(), 0.8, 0.5, -1.5),   // damp patch
};

// One 0.25° scan from the room's centre, its planes, and the agent's 10 shots around (every 36°) at each of the tilts
// -30°, 0° and 30° (rows overlapping by 7°: the walls 1.5 m away from 0.1 to 2.9 m up), through the simulator's true
// camera at half the A65's resolution (vignetting and 0.4 K noise included).
std::vector<Anomaly> SurveyNarrow(const sim::World& world) {
  const Eigen::Isometry3d scanner_pose = PlanarPose(1.5, 1.5, 0.0) * Eigen::Translation3d(0, 0, 1.4);
  const sim::RayCaster caster(world.mesh);
  sim::SimScanner scanner(
      caster, [] { return Eigen::Isometry3d::Identity(); }, 5);
  const PointCloud scan = scanner.CaptureAt(scanner_pose, testing::CoarseScan(0.25)).points;
  PlaneMap plane_map;
  plane_map.AddScan("scan-1", scanner_pose, scan);

  sim::SimThermalCameraSettings camera_settings;  // half the A65's pixels each way keeps the test quick: 8 mm at 3 m
  camera_settings.width_px = 320;
  camera_settings.height_px = 256;
  sim::SimThermalCamera camera(
      world, caster, [&] { return scanner_pose; }, 13, camera_settings);
  std::vector<ThermalShot> shots;
  for (const double tilt_deg : {-30.0, 0.0, 30.0}) {
    for (int i = 0; i < 10; ++i) shots.push_back(testing::ToShot(camera.Shoot(36.0 * i, tilt_deg)));
  }
  const PointTemperatures temperatures =
      TemperaturesOfScan(scan.points, shots, testing::TrueCalibration(camera_settings));
  ThermalPoints points;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (!std::isfinite(temperatures.celsius[i])) continue;
    points.points_mission.push_back(scanner_pose * scan.points[i]);
    points.temperature_c.push_back(temperatures.celsius[i]);
    points.weight.push_back(temperatures.weight[i]);
  }
  ThermalVoxelModel model;
  model.SetPlanes(plane_map.Planes());
  model.AddScan(1, std::move(points));
  return FindAnomalies(model.Maps(), AnomalySettings{});
}

TEST(ThermalAnomaliesWorld, PlantedPatchesInTheNarrowRoomAreReportedWhereTheyAreWithTheirDeltaT) {
  const std::vector<Anomaly> anomalies = SurveyNarrow(NarrowRoom(kPlanted));
  for (const Anomaly& anomaly : anomalies) {
    std::printf("reported: %s at (%.3f, %.3f, %.3f), %.3f m2, dT %+.2f K, confidence %.2f\n",
                std::string(AnomalyKindName(anomaly.kind)).c_str(), anomaly.centre_mission.x(),
                anomaly.centre_mission.y(), anomaly.centre_mission.z(), anomaly.area_m2, anomaly.delta_k,
                anomaly.confidence);
  }
  std::vector<bool> claimed(anomalies.size(), false);
  for (const sim::ThermalPatch& patch : kPlanted) {
    std::size_t nearest = anomalies.size();
    double nearest_m = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < anomalies.size(); ++a) {
      if ((anomalies[a].delta_k < 0) != (patch.delta_k < 0)) continue;
      const double distance_m = (anomalies[a].centre_mission - patch.centre).norm();
      if (distance_m < nearest_m) {
        nearest = a;
        nearest_m = distance_m;
      }
    }
    ASSERT_LT(nearest, anomalies.size()) << "nothing reported for the patch of " << patch.delta_k << " K";
    claimed[nearest] = true;
    std::printf("planted %+.1f K at (%.2f, %.2f, %.2f): centre off by %.3f m, dT %+.2f K\n", patch.delta_k,
                patch.centre.x(), patch.centre.y(), patch.centre.z(), nearest_m, anomalies[nearest].delta_k);
    EXPECT_LE(nearest_m, 0.2) << "the patch of " << patch.delta_k << " K";
    EXPECT_NEAR(anomalies[nearest].delta_k, patch.delta_k, 0.5) << "the patch of " << patch.delta_k << " K";
    EXPECT_EQ(anomalies[nearest].kind, patch.delta_k < 0 ? AnomalyKind::kCold : AnomalyKind::kWarm);
  }
  EXPECT_EQ(std::count(claimed.begin(), claimed.end(), false), 0) << "reports no planted patch explains";
}

TEST(ThermalAnomaliesWorld, TheNarrowRoomWithoutAnyYieldsNone) {
  const std::vector<Anomaly> anomalies = SurveyNarrow(NarrowRoom({}));
  for (const Anomaly& anomaly : anomalies) {
    ADD_FAILURE() << AnomalyKindName(anomaly.kind) << " anomaly at " << anomaly.centre_mission.transpose() << ", "
                  << anomaly.area_m2 << " m2, dT " << anomaly.delta_k << " K";
  }
}

}  // namespace
}  // namespace vantage::thermal_model
