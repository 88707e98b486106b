#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/mesh.hpp"
#include "sim/mesh_io/surface_sampling.hpp"

namespace vantage::eval {

// The ground-truth samples with the exposed-side normal of the triangle each lies on.
struct SampledSurface {
  std::vector<sim::SurfaceSample> samples;
  std::vector<Eigen::Vector3d> normals;  // unit, one per sample
  std::vector<std::uint32_t> triangles;  // the mesh triangle each sample lies on (its true temperature's)
};

// The same samples as sim::SampleSurface (it samples each triangle on its own, so sampling one triangle at a time
// gives them in the same order), each with its triangle's normal (the mesh is counter-clockwise from the exposed side).
SampledSurface SampleSurfaceWithNormals(const sim::TriangleMesh& mesh, double spacing_m);

}  // namespace vantage::eval
