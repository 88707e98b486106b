#include "vantage/geometry/voxel_key.hpp"

#include <absl/container/flat_hash_set.h>

namespace vantage {

std::vector<Eigen::Vector3d> VoxelSample(const std::vector<Eigen::Vector3d>& points, double voxel_m) {
  if (voxel_m <= 0.0) return points;
  absl::flat_hash_set<std::uint64_t> occupied;
  occupied.reserve(points.size() / 4);
  std::vector<Eigen::Vector3d> sampled;
  for (const Eigen::Vector3d& p : points) {
    if (occupied.insert(PackedVoxelKey(p, voxel_m)).second) sampled.push_back(p);
  }
  return sampled;
}

}  // namespace vantage
