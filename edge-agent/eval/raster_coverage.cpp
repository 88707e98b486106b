#include "eval/raster_coverage.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace vantage::eval {
namespace {

std::uint64_t CellKey(const Eigen::Vector3d& point, double cell_m) {
  const auto x = static_cast<std::int32_t>(std::floor(point.x() / cell_m));
  const auto y = static_cast<std::int32_t>(std::floor(point.y() / cell_m));
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
}

}  // namespace

RasterCoverage ComputeRasterCoverage(const std::vector<sim::SurfaceSample>& samples,
                                     const std::vector<Eigen::Vector3d>& points_world, double cell_m) {
  std::unordered_set<std::uint64_t> truth;
  for (const sim::SurfaceSample& sample : samples) truth.insert(CellKey(sample.point, cell_m));
  std::unordered_set<std::uint64_t> covered;
  for (const Eigen::Vector3d& point : points_world) {
    const std::uint64_t key = CellKey(point, cell_m);
    if (truth.count(key)) covered.insert(key);
  }
  RasterCoverage result;
  result.cell_m = cell_m;
  result.truth_cells = truth.size();
  result.covered_cells = covered.size();
  return result;
}

}  // namespace vantage::eval
