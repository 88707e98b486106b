#include "sim/worlds/thermal_field.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace vantage::sim {

Eigen::Vector3d ThermalPatch::HorizontalAxis() const {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d horizontal = Eigen::Vector3d::UnitZ().cross(n);
  if (horizontal.norm() > 1e-6) return horizontal.normalized();
  return (Eigen::Vector3d::UnitX() - n.x() * n).normalized();  // a floor or ceiling patch
}

Eigen::Vector3d ThermalPatch::OtherAxis() const { return normal.normalized().cross(HorizontalAxis()); }

bool ThermalPatch::Covers(const Eigen::Vector3d& point, const Eigen::Vector3d& surface_normal) const {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d offset = point - centre;
  return std::abs(offset.dot(n)) <= thickness_m && std::abs(surface_normal.dot(n)) >= 0.9 &&
         std::abs(offset.dot(HorizontalAxis())) <= size_m.x() / 2 &&
         std::abs(offset.dot(OtherAxis())) <= size_m.y() / 2;
}

double ThermalField::TemperatureK(const TriangleMesh& mesh, std::size_t triangle, const Eigen::Vector3d& point) const {
  double temperature = base_k[triangle];
  if (!patches.empty()) {
    const auto& corners = mesh.triangles[triangle];
    const Eigen::Vector3d& a = mesh.vertices[corners[0]];
    const Eigen::Vector3d normal = (mesh.vertices[corners[1]] - a).cross(mesh.vertices[corners[2]] - a).normalized();
    for (const ThermalPatch& patch : patches) {
      if (patch.Covers(point, normal)) temperature += patch.delta_k;
    }
  }
  if (GroupOf(mesh.classes[triangle]) != ClassGroup::kStructural) return temperature;
  for (const ThermalLine& line : lines) {
    const Eigen::Vector3d ab = line.b - line.a;
    const double t = std::clamp((point - line.a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    const double d2 = (point - (line.a + t * ab)).squaredNorm();
    temperature += line.delta_k * std::exp(-d2 / (2 * line.width_m * line.width_m));
  }
  for (const ThermalSpot& spot : spots) {
    const double d2 = (point - spot.centre).squaredNorm();
    temperature += spot.delta_k * std::exp(-d2 / (2 * spot.radius_m * spot.radius_m));
  }
  return temperature;
}

ThermalField UniformThermalField(const TriangleMesh& mesh, double temperature_k) {
  ThermalField field;
  field.base_k.assign(mesh.triangle_count(), static_cast<float>(temperature_k));
  return field;
}

}  // namespace vantage::sim
