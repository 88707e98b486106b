#include "vantage/registration/preprocess.hpp"

#include <cmath>

#include <absl/container/flat_hash_set.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "vantage/geometry/kdtree.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/geometry/voxel_key.hpp"

namespace vantage::registration {
namespace {

template <class Keep>
PointCloud Select(const PointCloud& cloud, Keep keep) {
  PointCloud out;
  out.points.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!keep(i)) continue;
    out.points.push_back(cloud.points[i]);
    if (cloud.has_intensity()) out.intensities.push_back(cloud.intensities[i]);
  }
  return out;
}

}  // namespace

PointCloud DropNonFinite(const PointCloud& cloud) {
  return Select(cloud, [&](std::size_t i) { return cloud.points[i].allFinite(); });
}

PointCloud RangeFilter(const PointCloud& cloud, double min_range_m, double max_range_m) {
  const double min_squared = min_range_m * min_range_m;
  const double max_squared = max_range_m * max_range_m;
  return Select(cloud, [&](std::size_t i) {
    const double squared = cloud.points[i].squaredNorm();
    return squared >= min_squared && squared <= max_squared;
  });
}

PointCloud RemoveStatisticalOutliers(const PointCloud& cloud, int neighbours, double std_ratio) {
  if (cloud.size() <= static_cast<std::size_t>(neighbours)) return cloud;
  const PointKdTree tree(cloud.points);
  std::vector<double> mean_distance(cloud.size());
  // k + 1 because the nearest neighbour of a point is itself.
  const std::size_t k = static_cast<std::size_t>(neighbours) + 1;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cloud.size(), 2048), [&](const auto& range) {
    std::vector<std::uint32_t> indices(k);
    std::vector<double> squared(k);
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const std::size_t found = tree.KNearest(cloud.points[i], k, indices.data(), squared.data());
      double sum = 0.0;
      for (std::size_t j = 1; j < found; ++j) sum += std::sqrt(squared[j]);
      mean_distance[i] = found > 1 ? sum / static_cast<double>(found - 1) : 0.0;
    }
  });
  double sum = 0.0, sum_squared = 0.0;
  for (double d : mean_distance) {
    sum += d;
    sum_squared += d * d;
  }
  const double n = static_cast<double>(mean_distance.size());
  const double mean = sum / n;
  const double std_dev = std::sqrt(std::max(0.0, sum_squared / n - mean * mean));
  const double limit = mean + std_ratio * std_dev;
  return Select(cloud, [&](std::size_t i) { return mean_distance[i] <= limit; });
}

PointCloud FilterAndDownsample(const PointCloud& scan, const PreprocessSettings& settings) {
  const double min_squared = settings.min_range_m * settings.min_range_m;
  const double max_squared = settings.max_range_m * settings.max_range_m;
  absl::flat_hash_set<std::uint64_t> occupied;
  if (settings.voxel_m > 0.0) occupied.reserve(scan.size() / 2);
  return Select(scan, [&](std::size_t i) {
    const Eigen::Vector3d& p = scan.points[i];
    if (!p.allFinite()) return false;
    const double squared = p.squaredNorm();
    if (squared < min_squared || squared > max_squared) return false;
    return settings.voxel_m <= 0.0 || occupied.insert(PackedVoxelKey(p, settings.voxel_m)).second;
  });
}

PointCloud Preprocess(const PointCloud& scan, const PreprocessSettings& settings) {
  PointCloud cloud = FilterAndDownsample(scan, settings);
  if (settings.remove_statistical_outliers) {
    cloud = RemoveStatisticalOutliers(cloud, settings.outlier_neighbours, settings.outlier_std_ratio);
  }
  return cloud;
}

}  // namespace vantage::registration
