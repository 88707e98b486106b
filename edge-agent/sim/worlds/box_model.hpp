#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/mesh.hpp"
#include "sim/worlds/floor_grid.hpp"

namespace vantage::sim {

// One step of building a world out of axis-aligned boxes: fill the box with solid material of a class and
// temperature, or carve it empty. Later steps override earlier ones where they overlap.
struct BoxStep {
  Eigen::Vector3d min;
  Eigen::Vector3d max;
  bool solid = true;
  SurfaceClass surface_class = SurfaceClass::kWall;
  double temperature_k = 293.15;
};

// The exposed surface of a box model: every face between a solid cell and an empty one, facing the empty side, with
// the class and temperature of the solid step it belongs to. Coplanar neighbouring faces of the same step are merged
// into rectangles, so a plain wall is two triangles. Faces on the model's outer boundary are not exposed.
struct BoxModelSurface {
  TriangleMesh mesh;
  std::vector<std::uint32_t> triangle_step;  // index into the steps, per triangle
};

BoxModelSurface MeshBoxModel(const std::vector<BoxStep>& steps);

// Free floor: where the model is empty from z = 0 up to `clearance_height_m` (everything the robot, mast and scanner
// included, could hit) and solid just below z = 0.
FloorGrid FloorOfBoxModel(const std::vector<BoxStep>& steps, double resolution_m, double clearance_height_m);

}  // namespace vantage::sim
