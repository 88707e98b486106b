#include "sim/worlds/thermal_field.hpp"

#include <algorithm>
#include <cmath>

namespace vantage::sim {

double ThermalField::TemperatureK(const TriangleMesh& mesh, std::size_t triangle, const Eigen::Vector3d& point) const {
  double temperature = base_k[triangle];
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
