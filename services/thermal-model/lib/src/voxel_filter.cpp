#include "vantage/thermal_model/voxel_filter.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "vantage/geometry/voxel_key.hpp"

namespace vantage::thermal_model {
namespace {

// (key, index) pairs of the points, sorted: runs of one key are one voxel. Sorting a million pairs on two threads is
// several times faster than a million random hash probes here, and gives the voxels in key order for free.
std::vector<std::pair<std::uint64_t, std::uint32_t>> SortedKeys(const std::vector<std::uint64_t>& keys) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted(keys.size());
  tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
    sorted[i] = {keys[i], static_cast<std::uint32_t>(i)};
  });
  tbb::parallel_sort(sorted.begin(), sorted.end());
  return sorted;
}

}  // namespace

std::vector<Eigen::Vector3f> VoxelFilter(const std::vector<Eigen::Vector3d>& scanner_points, double voxel_m) {
  constexpr std::uint64_t kInvalid = ~std::uint64_t{0};
  std::vector<std::uint64_t> keys(scanner_points.size());
  tbb::parallel_for(std::size_t{0}, scanner_points.size(), [&](std::size_t i) {
    keys[i] = scanner_points[i].allFinite() ? PackedVoxelKey(scanner_points[i], voxel_m) : kInvalid;
  });
  const auto sorted = SortedKeys(keys);
  std::vector<Eigen::Vector3f> filtered;
  for (std::size_t begin = 0; begin < sorted.size();) {
    std::size_t end = begin;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    while (end < sorted.size() && sorted[end].first == sorted[begin].first) sum += scanner_points[sorted[end++].second];
    if (sorted[begin].first != kInvalid) filtered.push_back((sum / static_cast<double>(end - begin)).cast<float>());
    begin = end;
  }
  return filtered;
}

void AccumulateScan(VoxelMap& map, const std::vector<Eigen::Vector3f>& scanner_points, const Eigen::Isometry3d& pose,
                    int sign, std::vector<std::uint64_t>& changed) {
  const double voxel_m = map.voxel_m();
  const Eigen::Vector3d origin = pose.translation();
  std::vector<Eigen::Vector3d> points(scanner_points.size());
  std::vector<std::uint64_t> keys(scanner_points.size());
  tbb::parallel_for(std::size_t{0}, scanner_points.size(), [&](std::size_t i) {
    points[i] = pose * scanner_points[i].cast<double>();
    keys[i] = PackedVoxelKey(points[i], voxel_m);
  });
  const auto sorted = SortedKeys(keys);
  for (std::size_t begin = 0; begin < sorted.size();) {
    const std::uint64_t key = sorted[begin].first;
    const Eigen::Vector3d corner = VoxelCorner(key, voxel_m);
    VoxelSums delta;
    std::size_t end = begin;
    for (; end < sorted.size() && sorted[end].first == key; ++end) {
      const Eigen::Vector3d& p = points[sorted[end].second];
      const Eigen::Vector3d local = (p - corner) * kSumUnitsPerMetre;
      const std::int64_t q[3] = {std::llround(local.x()), std::llround(local.y()), std::llround(local.z())};
      const Eigen::Vector3d to_scanner = (origin - p).normalized() * kViewUnits;
      ++delta.count;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        delta.sum[axis] += q[axis];
        delta.view[axis] += std::llround(to_scanner[static_cast<Eigen::Index>(axis)]);
      }
      delta.outer[0] += q[0] * q[0];
      delta.outer[1] += q[0] * q[1];
      delta.outer[2] += q[0] * q[2];
      delta.outer[3] += q[1] * q[1];
      delta.outer[4] += q[1] * q[2];
      delta.outer[5] += q[2] * q[2];
    }
    begin = end;
    // Integers: adding then subtracting the same scan restores the sums exactly, in any order.
    VoxelSums& sums = map.FindOrAdd(key).sums;
    sums.count += sign * delta.count;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      sums.sum[axis] += sign * delta.sum[axis];
      sums.view[axis] += sign * delta.view[axis];
    }
    for (std::size_t k = 0; k < 6; ++k) sums.outer[k] += sign * delta.outer[k];
    if (sums.count <= 0) map.Erase(key);
    changed.push_back(key);
  }
}

}  // namespace vantage::thermal_model
