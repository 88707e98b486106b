#include "sim/mesh.hpp"

#include <Eigen/Geometry>

namespace vantage::sim {

void AddQuad(TriangleMesh& mesh, const Eigen::Vector3d& corner, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
             SurfaceClass surface_class) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back(corner);
  mesh.vertices.push_back(corner + u);
  mesh.vertices.push_back(corner + u + v);
  mesh.vertices.push_back(corner + v);
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 3});
  mesh.classes.push_back(surface_class);
  mesh.classes.push_back(surface_class);
}

void AddBox(TriangleMesh& mesh, const Eigen::Vector3d& min, const Eigen::Vector3d& max, SurfaceClass surface_class,
            bool with_top, bool with_bottom) {
  const Eigen::Vector3d size = max - min;
  const Eigen::Vector3d dx(size.x(), 0, 0), dy(0, size.y(), 0), dz(0, 0, size.z());
  AddQuad(mesh, min, dx, dz, surface_class);                                          // y = min, normal -y
  AddQuad(mesh, Eigen::Vector3d(max.x(), max.y(), min.z()), -dx, dz, surface_class);  // y = max, normal +y
  AddQuad(mesh, Eigen::Vector3d(min.x(), max.y(), min.z()), -dy, dz, surface_class);  // x = min, normal -x
  AddQuad(mesh, Eigen::Vector3d(max.x(), min.y(), min.z()), dy, dz, surface_class);   // x = max, normal +x
  if (with_top) AddQuad(mesh, Eigen::Vector3d(min.x(), min.y(), max.z()), dx, dy, surface_class);
  if (with_bottom) AddQuad(mesh, min, dy, dx, surface_class);
}

double TriangleArea(const TriangleMesh& mesh, std::size_t triangle) {
  const auto& t = mesh.triangles[triangle];
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  return 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
}

double TotalArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (std::size_t i = 0; i < mesh.triangle_count(); ++i) area += TriangleArea(mesh, i);
  return area;
}

}  // namespace vantage::sim
