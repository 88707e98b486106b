#include "eval/coverage.hpp"

#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "vantage/geometry/kdtree.hpp"

namespace vantage::eval {

std::vector<std::uint8_t> CoveredSamples(const std::vector<sim::SurfaceSample>& samples,
                                         const std::vector<Eigen::Vector3d>& points_world, double distance_m) {
  std::vector<std::uint8_t> covered(samples.size(), 0);
  if (points_world.empty()) return covered;
  const PointKdTree tree(points_world);
  const double limit_squared = distance_m * distance_m;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, samples.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        std::uint32_t nearest = 0;
                        double distance_squared = 0.0;
                        if (tree.KNearest(samples[i].point, 1, &nearest, &distance_squared) == 1) {
                          covered[i] = distance_squared <= limit_squared ? 1 : 0;
                        }
                      }
                    });
  return covered;
}

CoverageResult TallyCoverage(const std::vector<sim::SurfaceSample>& samples, const std::vector<std::uint8_t>& covered,
                             const std::vector<std::uint8_t>& within) {
  CoverageResult result;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!within.empty() && !within[i]) continue;
    const sim::SurfaceSample& sample = samples[i];
    const double covered_m2 = covered[i] ? sample.area_m2 : 0.0;
    for (AreaShare* share : {&result.overall, &result.by_group[static_cast<int>(sim::GroupOf(sample.surface_class))],
                             &result.by_class[static_cast<int>(sample.surface_class)]}) {
      share->total_m2 += sample.area_m2;
      share->covered_m2 += covered_m2;
    }
  }
  return result;
}

CoverageResult Coverage(const std::vector<sim::SurfaceSample>& samples,
                        const std::vector<Eigen::Vector3d>& points_world, double distance_m) {
  return TallyCoverage(samples, CoveredSamples(samples, points_world, distance_m));
}

}  // namespace vantage::eval
