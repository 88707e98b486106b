#include "sim/worlds/calibration_target.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "sim/sensors/ray_caster.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/settings_check.hpp"

namespace vantage::sim {
namespace {

// Whether the disc of `target` (to 1.5 radii, the scanner's and the camera's blur aside) is in clear sight from the
// eye and from four points `offset_m` beside it across the line of sight: nothing of the world before it on any of the
// lines to its rim.
bool InClearSight(const RayCaster& caster, const Eigen::Vector3d& eye, const CalibrationTarget& target,
                  double offset_m) {
  constexpr int kRimPoints = 16;
  constexpr double kMarginM = 0.02;  // a surface this close behind the rim is the one the target is stuck to
  const Eigen::Vector3d normal = target.normal.normalized();
  const Eigen::Vector3d centre = target.centre + target.standoff_m * normal;
  const Eigen::Vector3d view = (centre - eye).normalized();
  const Eigen::Vector3d across = view.unitOrthogonal(), across2 = view.cross(across);
  const Eigen::Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
  const Eigen::Vector3d origins[5] = {eye, eye + offset_m * across, eye - offset_m * across, eye + offset_m * across2,
                                      eye - offset_m * across2};
  for (const Eigen::Vector3d& origin : origins) {
    for (int i = 0; i <= kRimPoints; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / kRimPoints;
      const Eigen::Vector3d point =
          i == kRimPoints ? centre : centre + 1.5 * target.radius_m * (std::cos(angle) * e1 + std::sin(angle) * e2);
      const Eigen::Vector3d to_point = point - origin;
      const double distance_m = to_point.norm();
      const RayHit hit = caster.Cast(origin, to_point / distance_m, distance_m);
      if (hit.hit && hit.distance_m < distance_m - kMarginM) return false;
    }
  }
  return true;
}

}  // namespace

void PlaceCalibrationTarget(World& world, const CalibrationTarget& target) {
  TriangleMesh& mesh = world.mesh;
  const Eigen::Vector3d normal = target.normal.normalized();
  const Eigen::Vector3d centre = target.centre + target.standoff_m * normal;
  // e1 × e2 = normal, so the fan below turns counter-clockwise seen from the front.
  const Eigen::Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
  const auto first_triangle = mesh.triangle_count();
  const auto hub = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back(centre);
  for (int i = 0; i < target.segments; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / target.segments;
    mesh.vertices.push_back(centre + target.radius_m * (std::cos(angle) * e1 + std::sin(angle) * e2));
  }
  for (int i = 0; i < target.segments; ++i) {
    const auto a = hub + 1 + static_cast<std::uint32_t>(i);
    const auto b = hub + 1 + static_cast<std::uint32_t>((i + 1) % target.segments);
    mesh.triangles.push_back({hub, a, b});
    mesh.classes.push_back(SurfaceClass::kFurniture);
  }
  mesh.reflectance.resize(first_triangle, -1.0f);
  mesh.reflectance.resize(mesh.triangle_count(), static_cast<float>(target.reflectance));
  world.thermal.base_k.resize(first_triangle);
  world.thermal.base_k.resize(mesh.triangle_count(), static_cast<float>(target.temperature_k));
  world.calibration_targets.push_back(target);
}

std::optional<std::string> Validate(const TargetLayout& layout) {
  SettingsCheck check;
  check.Range("pan_deg", layout.pan_deg, -360.0, 360.0, "deg")
      .Range("tilt_deg", layout.tilt_deg, -90.0, 90.0, "deg")
      .Above("horizontal_fov_deg", layout.horizontal_fov_deg, 0.0, 170.0, "deg")
      .Above("vertical_fov_deg", layout.vertical_fov_deg, 0.0, 170.0, "deg")
      .Range("fov_fraction", layout.fov_fraction, 0.0, 1.0, "")
      .Count("columns", static_cast<std::uint64_t>(std::max(layout.columns, 0)), 1, 100, "")
      .Count("rows", static_cast<std::uint64_t>(std::max(layout.rows, 0)), 1, 100, "")
      .Range("min_distance_m", layout.min_distance_m, 0.0, 100.0, "m")
      .Above("max_distance_m", layout.max_distance_m, 0.0, 1000.0, "m")
      .Require(layout.min_distance_m < layout.max_distance_m, "min_distance_m must be below max_distance_m")
      .Range("min_incidence_cos", layout.min_incidence_cos, 0.0, 1.0, "")
      .Range("stand_clearance_m", layout.stand_clearance_m, 0.0, 10.0, "m")
      .Range("clear_sight_m", layout.clear_sight_m, 0.0, 10.0, "m");
  for (const double depth : layout.stand_depths_m) check.Range("stand_depths_m", depth, 0.1, 100.0, "m");
  return check.error();
}

TargetLayout CalibrationSetUp(double pan_deg, double tilt_deg, double horizontal_fov_deg, double vertical_fov_deg) {
  TargetLayout layout;
  layout.pan_deg = pan_deg;
  layout.tilt_deg = tilt_deg;
  layout.horizontal_fov_deg = horizontal_fov_deg;
  layout.vertical_fov_deg = vertical_fov_deg;
  layout.columns = layout.rows = 4;
  layout.fov_fraction = 0.6;  // a disc 2 m away is 62 px across; the camera sits 10 cm above the scanner
  // The scan side of a pair is the mean of the disc's samples, off its centre by the sampling's phase: at the missions'
  // 0.25° step up to 0.8 mm (0.3 px) at 2 m, but 3.7 mm (0.7 px) at 4 m, where 65 samples 1.7 cm apart cover the disc.
  // Hence surfaces within 3 m, and stands at 1.5, 2 and 2.5 m.
  layout.max_distance_m = 3.0;
  layout.stand_depths_m = {1.5, 2.0, 2.5};
  layout.clear_sight_m = 0.2;  // the simulated camera is 16 cm from the scanner's centre
  return layout;
}

std::vector<CalibrationTarget> PlaceTargetsInView(World& world, const Eigen::Vector3d& eye,
                                                  const TargetLayout& layout) {
  if (const std::optional<std::string> error = Validate(layout)) {
    throw std::invalid_argument("target layout: " + *error);
  }
  constexpr double kRad = std::numbers::pi / 180.0;
  std::vector<CalibrationTarget> placed;
  {
    const RayCaster caster(world.mesh);  // of the world before any of these targets, which are thin enough not to
                                         // hide one another on a grid this coarse
    for (int row = 0; row < layout.rows; ++row) {
      for (int column = 0; column < layout.columns; ++column) {
        const auto spread = [&](int i, int n) {
          return n == 1 ? 0.0 : (2.0 * i / (n - 1) - 1.0) * layout.fov_fraction;
        };
        const double azimuth = (layout.pan_deg + spread(column, layout.columns) * layout.horizontal_fov_deg / 2) * kRad;
        const double elevation = (layout.tilt_deg + spread(row, layout.rows) * layout.vertical_fov_deg / 2) * kRad;
        const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth),
                                        std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
        const RayHit hit = caster.Cast(eye, direction, 100.0);
        if (hit.hit && hit.distance_m < layout.min_distance_m) continue;
        bool on_surface = hit.hit && hit.distance_m <= layout.max_distance_m &&
                          world.mesh.classes[hit.triangle] != SurfaceClass::kWindow;
        Eigen::Vector3d normal = on_surface ? caster.unit_normals()[hit.triangle] : -direction;
        if (normal.dot(direction) > 0) normal = -normal;
        if (-normal.dot(direction) < layout.min_incidence_cos) on_surface = false;
        CalibrationTarget target = layout.target;
        if (on_surface) {
          target.centre = eye + hit.distance_m * direction;
          target.normal = normal;
        } else {
          if (layout.stand_depths_m.empty()) continue;
          const double depth =
              layout.stand_depths_m[static_cast<std::size_t>(row + column) % layout.stand_depths_m.size()];
          if (depth < layout.min_distance_m) continue;
          if (hit.hit && depth > hit.distance_m - layout.stand_clearance_m) continue;
          target.centre = eye + depth * direction;
          target.normal = -direction;
        }
        if (layout.clear_sight_m > 0 && !InClearSight(caster, eye, target, layout.clear_sight_m)) continue;
        placed.push_back(target);
      }
    }
  }
  for (const CalibrationTarget& target : placed) PlaceCalibrationTarget(world, target);
  return placed;
}

}  // namespace vantage::sim
