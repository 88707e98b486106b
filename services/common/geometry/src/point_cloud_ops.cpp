#include "vantage/geometry/point_cloud_ops.hpp"

#include <cmath>
#include <unordered_set>

namespace vantage {

PointCloud Transformed(const PointCloud& cloud, const Eigen::Isometry3d& transform) {
  PointCloud out;
  out.points.reserve(cloud.size());
  for (const Eigen::Vector3d& point : cloud.points) out.points.push_back(transform * point);
  out.intensities = cloud.intensities;
  return out;
}

Eigen::Vector3i VoxelOf(const Eigen::Vector3d& point, double voxel_m) {
  return (point / voxel_m).array().floor().cast<int>();
}

PointCloud VoxelDownsample(const PointCloud& cloud, double voxel_m) {
  PointCloud out;
  std::unordered_set<Eigen::Vector3i, VoxelHash> occupied;
  occupied.reserve(cloud.size() / 2);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!occupied.insert(VoxelOf(cloud.points[i], voxel_m)).second) continue;
    out.points.push_back(cloud.points[i]);
    if (cloud.has_intensity()) out.intensities.push_back(cloud.intensities[i]);
  }
  return out;
}

}  // namespace vantage
