#include "sim/mesh_io/surface_sampling.hpp"

#include <algorithm>
#include <cmath>

namespace vantage::sim {

std::vector<SurfaceSample> SampleSurface(const TriangleMesh& mesh, double spacing_m) {
  // Roberts' R2 sequence (plastic-number steps) fills the unit square evenly; folding the upper half onto the lower
  // one keeps the density uniform on the triangle.
  constexpr double kPlastic = 1.32471795724474602596;
  constexpr double kStepU = 1.0 / kPlastic, kStepV = 1.0 / (kPlastic * kPlastic);
  std::vector<SurfaceSample> samples;
  samples.reserve(static_cast<std::size_t>(TotalArea(mesh) / (spacing_m * spacing_m)) + mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const double area = TriangleArea(mesh, t);
    if (area <= 0.0) continue;
    const auto count = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(area / (spacing_m * spacing_m))));
    const Eigen::Vector3d& a = mesh.vertices[mesh.triangles[t][0]];
    const Eigen::Vector3d ab = mesh.vertices[mesh.triangles[t][1]] - a;
    const Eigen::Vector3d ac = mesh.vertices[mesh.triangles[t][2]] - a;
    for (std::size_t i = 0; i < count; ++i) {
      double u = std::fmod(0.5 + kStepU * static_cast<double>(i), 1.0);
      double v = std::fmod(0.5 + kStepV * static_cast<double>(i), 1.0);
      if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
      }
      samples.push_back({a + u * ab + v * ac, mesh.classes[t], area / static_cast<double>(count)});
    }
  }
  return samples;
}

}  // namespace vantage::sim
