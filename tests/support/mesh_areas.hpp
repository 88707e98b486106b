#pragma once

// A simulated world mesh's area per surface class, for tests of the worlds and the mesh files.

#include <map>

#include "sim/mesh_io/mesh.hpp"

namespace vantage::testing {

inline std::map<sim::SurfaceClass, double> AreaByClass(const sim::TriangleMesh& mesh) {
  std::map<sim::SurfaceClass, double> area;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) area[mesh.classes[t]] += sim::TriangleArea(mesh, t);
  return area;
}

}  // namespace vantage::testing
