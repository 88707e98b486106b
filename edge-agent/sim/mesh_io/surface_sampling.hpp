#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/mesh.hpp"

namespace vantage::sim {

// A point of the ground-truth surface standing for `area_m2` of it.
struct SurfaceSample {
  Eigen::Vector3d point;
  SurfaceClass surface_class;
  double area_m2;
};

// Uniform area sampling of every triangle, about one sample per spacing² of area (at least one per triangle).
// Deterministic: a low-discrepancy sequence rather than random draws, so small test cases are exact to a percent.
std::vector<SurfaceSample> SampleSurface(const TriangleMesh& mesh, double spacing_m);

}  // namespace vantage::sim
