#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/surface_class.hpp"

namespace vantage::sim {

// A classified triangle mesh of exposed surfaces only, so the mesh itself is the ground-truth surface.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from the exposed side
  std::vector<SurfaceClass> classes;                    // one per triangle
  // The diffuse reflectance at the laser's wavelength of single triangles whose material is not their class's (a
  // retro-reflective target: above 1). Empty, or indexed by triangle; a missing or negative entry means the class's.
  std::vector<float> reflectance;

  std::size_t triangle_count() const { return triangles.size(); }
};

// Adds the parallelogram corner, corner + u, corner + u + v, corner + v as two triangles; the exposed side is the one
// u × v points to.
void AddQuad(TriangleMesh& mesh, const Eigen::Vector3d& corner, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
             SurfaceClass surface_class);

// Adds the faces of an axis-aligned box with outward normals: the four sides always, top and bottom on request
// (a box standing on the floor has no exposed bottom).
void AddBox(TriangleMesh& mesh, const Eigen::Vector3d& min, const Eigen::Vector3d& max, SurfaceClass surface_class,
            bool with_top, bool with_bottom);

// Adds a closed cylinder (a prism of `segments` sides, capped at both ends) around the axis from `from` to `to`.
void AddCylinder(TriangleMesh& mesh, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius_m,
                 int segments, SurfaceClass surface_class);

// Appends another mesh's vertices and triangles.
void Append(TriangleMesh& mesh, const TriangleMesh& other);

double TriangleArea(const TriangleMesh& mesh, std::size_t triangle);
double TotalArea(const TriangleMesh& mesh);

}  // namespace vantage::sim
