#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "thermal_voxels_synthetic.hpp"
#include "vantage/thermal_model/anomalies.hpp"

namespace vantage::thermal_model {
namespace {

// A rectangle on a surface: centre, its horizontal axis and the other in-plane axis, size along each, ΔT.
struct Patch {
  Eigen::Vector3d centre;
  Eigen::Vector3d along;
  Eigen::Vector3d across;
  double width_m;
  double height_m;
  double delta_k;

  bool Holds(const Eigen::Vector3d& point) const {
    const Eigen::Vector3d relative = point - centre;
    return std::abs(relative.dot(along)) <= 0.5 * width_m && std::abs(relative.dot(across)) <= 0.5 * height_m &&
           std::abs(relative.dot(along.cross(across))) < 0.05;
  }
};

// A 4 × 5 m room 2.7 m high: walls 19 °C at their foot warming 0.5 K per metre up, the floor 18.5 °C; the three
// cases of the issue planted on two of its walls.
const Patch kBridge{{0, 1.52, 1.23}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 0.3, 1.0, -4.0};
const Patch kDamp{{0, 3.71, 0.42}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 0.8, 0.5, -1.5};
const Patch kRadiator{{2.03, 0, 0.61}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 1.0, 0.6, 15.0};

double RoomField(const Eigen::Vector3d& point) {
  double temperature = point.z() < 0.01 ? 18.5 : 19.0 + 0.5 * point.z();
  for (const Patch& patch : {kBridge, kDamp, kRadiator}) {
    if (patch.Holds(point)) temperature += patch.delta_k;
  }
  return temperature;
}

std::vector<Plane> Room() {
  using synthetic::MakePlane;
  const double h = 2.7;
  return {
      synthetic::WallAtX(1, 0.0, 0.0, 5.0, h),
      MakePlane(2, PlaneLabel::kWall, Eigen::Vector3d::UnitY(), {{0, 0, 0}, {4, 0, 0}, {4, 0, h}, {0, 0, h}}),
      MakePlane(3, PlaneLabel::kWall, -Eigen::Vector3d::UnitX(), {{4, 0, 0}, {4, 5, 0}, {4, 5, h}, {4, 0, h}}),
      synthetic::FloorRect(4, 0.0, 4.0, 0.0, 5.0),
  };
}

// Three overlapping scans of every plane, 0.4 K noise on each point.
ThermalVoxelModel ScannedRoom(const synthetic::TemperatureField& field = RoomField) {
  ThermalVoxelModel model;
  const std::vector<Plane> planes = Room();
  model.SetPlanes(planes);
  for (std::uint32_t scan = 0; scan < 3; ++scan) {
    ThermalPoints points;
    for (const Plane& plane : planes) {
      synthetic::SampleSpec spec;
      spec.spacing_m = 0.025;
      spec.noise_k = 0.4;
      spec.seed = 100 * scan + plane.id;
      if (scan == 0) spec.coverage_max_u_m = 0.6;
      if (scan == 1) spec.coverage_min_u_m = -0.6;
      synthetic::Append(points, synthetic::SamplePlane(plane, field, spec));
    }
    model.AddScan(scan, std::move(points));
  }
  return model;
}

const Anomaly* Nearest(const std::vector<Anomaly>& anomalies, const Eigen::Vector3d& centre) {
  const Anomaly* best = nullptr;
  for (const Anomaly& anomaly : anomalies) {
    if (best == nullptr || (anomaly.centre_mission - centre).norm() < (best->centre_mission - centre).norm()) {
      best = &anomaly;
    }
  }
  return best;
}

TEST(ThermalAnomalies, PlantedCasesAreFoundWithTheirCentreAndDeltaAndNothingElse) {
  const ThermalVoxelModel model = ScannedRoom();
  const std::vector<Anomaly> anomalies = FindAnomalies(model.Maps(), AnomalySettings{});
  ASSERT_EQ(anomalies.size(), 3u);
  struct Expected {
    const Patch& patch;
    std::uint32_t plane_id;
    AnomalyKind kind;
  };
  for (const Expected& expected : {Expected{kBridge, 1, AnomalyKind::kCold}, Expected{kDamp, 1, AnomalyKind::kCold},
                                   Expected{kRadiator, 2, AnomalyKind::kWarm}}) {
    const Anomaly* found = Nearest(anomalies, expected.patch.centre);
    ASSERT_NE(found, nullptr);
    SCOPED_TRACE(expected.patch.delta_k);
    std::printf(
        "planted %+.1f K: found %s on plane %u, %.3f m off, delta %+.2f K, area %.3f m² (true %.3f), "
        "confidence %.2f, noise %.2f K\n",
        expected.patch.delta_k, std::string(AnomalyKindName(found->kind)).c_str(), found->plane_id,
        (found->centre_mission - expected.patch.centre).norm(), found->delta_k, found->area_m2,
        expected.patch.width_m * expected.patch.height_m, found->confidence, found->noise_k);
    EXPECT_EQ(found->plane_id, expected.plane_id);
    EXPECT_EQ(found->kind, expected.kind);
    EXPECT_LT((found->centre_mission - expected.patch.centre).norm(), 0.2);
    EXPECT_NEAR(found->delta_k, expected.patch.delta_k, 0.5);
    const double area = expected.patch.width_m * expected.patch.height_m;
    EXPECT_NEAR(found->area_m2, area, 0.35 * area);
    EXPECT_GT(found->confidence, 0.8);
    EXPECT_LE(found->confidence, 1.0);
    // The outline lies on the plane and holds the centre's neighbourhood.
    ASSERT_GE(found->outline_mission.size(), 4u);
    for (const Eigen::Vector3d& vertex : found->outline_mission) {
      EXPECT_LT((vertex - expected.patch.centre).norm(),
                0.5 * std::hypot(expected.patch.width_m, expected.patch.height_m) + 0.1);
    }
  }
}

TEST(ThermalAnomalies, PlanesWithoutAnyYieldNone) {
  const ThermalVoxelModel model = ScannedRoom();
  for (std::uint32_t plane_id : {3u, 4u}) {
    EXPECT_TRUE(FindPlaneAnomalies(*model.MapOf(plane_id), AnomalySettings{}).empty()) << "plane " << plane_id;
  }
}

TEST(ThermalAnomalies, ARoomWithoutAnyYieldsNone) {
  const ThermalVoxelModel model =
      ScannedRoom([](const Eigen::Vector3d& point) { return point.z() < 0.01 ? 18.5 : 19.0 + 0.5 * point.z(); });
  EXPECT_TRUE(FindAnomalies(model.Maps(), AnomalySettings{}).empty());
}

TEST(ThermalAnomalies, TheBaselineFollowsTheWallsGradientPastTheRadiator) {
  const ThermalVoxelModel model = ScannedRoom();
  const PlaneThermalMap& wall = *model.MapOf(2);
  const std::optional<ThermalBaseline> baseline = FitBaseline(wall, AnomalySettings{});
  ASSERT_TRUE(baseline);
  // Upright frame: v is height above the frame's origin (the wall's centroid, 1.35 m up).
  EXPECT_NEAR(baseline->gradient_k_per_m.y(), 0.5, 0.05);
  EXPECT_NEAR(baseline->gradient_k_per_m.x(), 0.0, 0.05);
  EXPECT_NEAR(baseline->At(Eigen::Vector2d::Zero()), 19.0 + 0.5 * 1.35, 0.05);
  EXPECT_LT(baseline->sigma_k, 0.2);
  // Without the tilt the wall's 1.35 K from foot to top counts as noise: σ, and with it the threshold, triples.
  AnomalySettings flat;
  flat.linear_baseline = false;
  const std::optional<ThermalBaseline> level = FitBaseline(wall, flat);
  ASSERT_TRUE(level);
  EXPECT_GT(level->sigma_k, 2.0 * baseline->sigma_k);
}

TEST(ThermalAnomalies, SettingsAreChecked) {
  EXPECT_FALSE(AnomalySettings{}.Validate());
  AnomalySettings bad;
  bad.sigma_factor = 0.0;
  EXPECT_TRUE(bad.Validate());
  EXPECT_EQ(AnomalyKindName(AnomalyKind::kWarm), "warm");
}

}  // namespace
}  // namespace vantage::thermal_model
