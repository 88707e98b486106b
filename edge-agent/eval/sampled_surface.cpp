#include "eval/sampled_surface.hpp"

#include <Eigen/Geometry>

namespace vantage::eval {

SampledSurface SampleSurfaceWithNormals(const sim::TriangleMesh& mesh, double spacing_m) {
  SampledSurface surface;
  sim::TriangleMesh one;
  one.triangles = {{0, 1, 2}};
  one.classes = {sim::SurfaceClass::kWall};
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& corners = mesh.triangles[t];
    one.vertices = {mesh.vertices[corners[0]], mesh.vertices[corners[1]], mesh.vertices[corners[2]]};
    one.classes[0] = mesh.classes[t];
    const std::vector<sim::SurfaceSample> samples = sim::SampleSurface(one, spacing_m);
    const Eigen::Vector3d normal = (one.vertices[1] - one.vertices[0]).cross(one.vertices[2] - one.vertices[0]);
    surface.samples.insert(surface.samples.end(), samples.begin(), samples.end());
    surface.normals.insert(surface.normals.end(), samples.size(), normal.normalized());
    surface.triangles.insert(surface.triangles.end(), samples.size(), static_cast<std::uint32_t>(t));
  }
  return surface;
}

}  // namespace vantage::eval
