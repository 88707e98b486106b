#pragma once

#include <cmath>
#include <cstdint>

#include <vector>

#include <Eigen/Core>

namespace vantage {

// A voxel index packed into 64 bits (21 bits an axis, offset to unsigned), for flat hash sets: hashing and comparing
// one integer is several times faster than an Eigen::Vector3i in std::unordered_set, which was most of the time of
// cropping a mission's map. 2²¹ voxels of 2 cm span 40 km an axis, centred on the mission origin.
inline std::uint64_t PackedVoxelKey(const Eigen::Vector3d& point, double voxel_m) {
  constexpr std::int64_t kOffset = std::int64_t{1} << 20;
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  const auto axis = [&](double v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel_m)) + kOffset) & kMask;
  };
  return axis(point.x()) << 42 | axis(point.y()) << 21 | axis(point.z());
}

// The first point of each voxel, in input order: what VoxelDownsample keeps, on a flat hash set of packed keys (ICP
// samples its source this way at every stage change).
std::vector<Eigen::Vector3d> VoxelSample(const std::vector<Eigen::Vector3d>& points, double voxel_m);

}  // namespace vantage
