#include "sim/mesh_io/mesh.hpp"

#include <cmath>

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

void AddCylinder(TriangleMesh& mesh, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius_m,
                 int segments, SurfaceClass surface_class) {
  const Eigen::Vector3d axis = to - from;
  const Eigen::Vector3d d = axis.normalized();
  // e1 × e2 = d, so increasing angle turns counter-clockwise about the axis.
  const Eigen::Vector3d e1 = d.unitOrthogonal(), e2 = d.cross(e1);
  std::vector<Eigen::Vector3d> ring(static_cast<std::size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    const double angle = 2.0 * M_PI * (i % segments) / segments;
    ring[static_cast<std::size_t>(i)] = from + radius_m * (std::cos(angle) * e1 + std::sin(angle) * e2);
  }
  auto triangle = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), {a, b, c});
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.classes.push_back(surface_class);
  };
  for (int i = 0; i < segments; ++i) {
    const Eigen::Vector3d& a0 = ring[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& a1 = ring[static_cast<std::size_t>(i) + 1];
    AddQuad(mesh, a0, a1 - a0, axis, surface_class);  // tangent × axis points outwards
    triangle(to, a0 + axis, a1 + axis);
    triangle(from, a1, a0);
  }
}

void Append(TriangleMesh& mesh, const TriangleMesh& other) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  if (!other.reflectance.empty()) {
    mesh.reflectance.resize(mesh.classes.size(), -1.0f);
    mesh.reflectance.insert(mesh.reflectance.end(), other.reflectance.begin(), other.reflectance.end());
    mesh.reflectance.resize(mesh.classes.size() + other.classes.size(), -1.0f);
  }
  mesh.classes.insert(mesh.classes.end(), other.classes.begin(), other.classes.end());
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
