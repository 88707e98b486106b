#include "sim/calibration_target.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "sim/world.hpp"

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

}  // namespace vantage::sim
