#include "sim/worlds/calibration_target.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "sim/sensors/ray_caster.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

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

std::vector<CalibrationTarget> PlaceTargetsInView(World& world, const Eigen::Vector3d& eye,
                                                  const TargetLayout& layout) {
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
        if (!hit.hit || hit.distance_m < layout.min_distance_m) continue;
        if (world.mesh.classes[hit.triangle] == SurfaceClass::kWindow) continue;
        Eigen::Vector3d normal = caster.unit_normals()[hit.triangle];
        if (normal.dot(direction) > 0) normal = -normal;
        if (-normal.dot(direction) < layout.min_incidence_cos) continue;
        CalibrationTarget target = layout.target;
        target.centre = eye + hit.distance_m * direction;
        target.normal = normal;
        placed.push_back(target);
      }
    }
  }
  for (const CalibrationTarget& target : placed) PlaceCalibrationTarget(world, target);
  return placed;
}

}  // namespace vantage::sim
