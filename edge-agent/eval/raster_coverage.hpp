#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "sim/mesh_io/surface_sampling.hpp"

namespace vantage::eval {

// BIMBot's coverage figure (CloudCompare's "Rasterize" tool): both clouds projected top-down onto a grid of
// `cell_m` cells; the share of cells holding ground-truth surface that also hold a registered point.
struct RasterCoverage {
  double cell_m = 0.1;
  std::size_t truth_cells = 0;
  std::size_t covered_cells = 0;
  double share() const {
    return truth_cells > 0 ? static_cast<double>(covered_cells) / static_cast<double>(truth_cells) : 0.0;
  }
};

RasterCoverage ComputeRasterCoverage(const std::vector<sim::SurfaceSample>& samples,
                                     const std::vector<Eigen::Vector3d>& points_world, double cell_m = 0.1);

}  // namespace vantage::eval
