#pragma once

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud.hpp"

namespace vantage {

// Applies a rigid transform to every point (intensities are kept).
PointCloud Transformed(const PointCloud& cloud, const Eigen::Isometry3d& transform);

// One point per occupied voxel of edge `voxel_m`: the first point that fell in it (keeps real measurements rather
// than averages, so thin structures stay sharp). Deterministic for a given input order.
PointCloud VoxelDownsample(const PointCloud& cloud, double voxel_m);

// Integer voxel coordinates of a point, and a hash for them, for voxel-keyed maps.
Eigen::Vector3i VoxelOf(const Eigen::Vector3d& point, double voxel_m);
struct VoxelHash {
  std::size_t operator()(const Eigen::Vector3i& voxel) const {
    return static_cast<std::size_t>(voxel.x()) * 73856093u ^ static_cast<std::size_t>(voxel.y()) * 19349669u ^
           static_cast<std::size_t>(voxel.z()) * 83492791u;
  }
};

}  // namespace vantage
