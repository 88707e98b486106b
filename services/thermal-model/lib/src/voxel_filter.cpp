#include "vantage/thermal_model/voxel_filter.hpp"

#include <algorithm>
#include <cmath>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>

#include "vantage/geometry/voxel_key.hpp"

namespace vantage::thermal_model {

std::vector<Eigen::Vector3f> VoxelFilter(const std::vector<Eigen::Vector3d>& scanner_points, double voxel_m) {
  struct Sum {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
  };
  absl::flat_hash_map<std::uint64_t, Sum> voxels;
  voxels.reserve(scanner_points.size() / 4);
  for (const Eigen::Vector3d& p : scanner_points) {
    if (!p.allFinite()) continue;
    Sum& voxel = voxels[PackedVoxelKey(p, voxel_m)];
    voxel.sum += p;
    ++voxel.count;
  }
  std::vector<std::pair<std::uint64_t, Eigen::Vector3f>> centroids;
  centroids.reserve(voxels.size());
  for (const auto& [key, voxel] : voxels) {
    centroids.emplace_back(key, (voxel.sum / voxel.count).cast<float>());
  }
  std::sort(centroids.begin(), centroids.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::Vector3f> filtered;
  filtered.reserve(centroids.size());
  for (const auto& [key, centroid] : centroids) filtered.push_back(centroid);
  return filtered;
}

void AccumulateScan(VoxelMap& map, const std::vector<Eigen::Vector3f>& scanner_points, const Eigen::Isometry3d& pose,
                    int sign, std::vector<std::uint64_t>& changed) {
  const double voxel_m = map.voxel_m();
  const Eigen::Vector3d origin = pose.translation();
  absl::flat_hash_set<std::uint64_t> touched;
  touched.reserve(scanner_points.size());
  for (const Eigen::Vector3f& scanner_point : scanner_points) {
    const Eigen::Vector3d p = pose * scanner_point.cast<double>();
    const std::uint64_t key = PackedVoxelKey(p, voxel_m);
    const Eigen::Vector3d local = (p - VoxelCorner(key, voxel_m)) * kSumUnitsPerMetre;
    const std::int64_t q[3] = {std::llround(local.x()), std::llround(local.y()), std::llround(local.z())};
    const Eigen::Vector3d to_scanner = (origin - p).normalized() * kViewUnits;
    Voxel& voxel = map.FindOrAdd(key);
    VoxelSums& sums = voxel.sums;
    sums.count += sign;
    for (int axis = 0; axis < 3; ++axis) {
      sums.sum[static_cast<std::size_t>(axis)] += sign * q[axis];
      sums.view[static_cast<std::size_t>(axis)] += sign * std::llround(to_scanner[axis]);
    }
    sums.outer[0] += sign * q[0] * q[0];
    sums.outer[1] += sign * q[0] * q[1];
    sums.outer[2] += sign * q[0] * q[2];
    sums.outer[3] += sign * q[1] * q[1];
    sums.outer[4] += sign * q[1] * q[2];
    sums.outer[5] += sign * q[2] * q[2];
    touched.insert(key);
  }
  for (const std::uint64_t key : touched) {
    const Voxel* voxel = map.Find(key);
    if (voxel != nullptr && voxel->sums.count <= 0) map.Erase(key);
    changed.push_back(key);
  }
}

}  // namespace vantage::thermal_model
