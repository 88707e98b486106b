#include "vantage/thermal_model/voxel_map.hpp"

#include <algorithm>
#include <cmath>

namespace vantage::thermal_model {
namespace {

constexpr std::int64_t kAxisOffset = std::int64_t{1} << 20;
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << 21) - 1;

}  // namespace

const Voxel* VoxelMap::Find(std::uint64_t key) const {
  const auto found = index_.find(key);
  return found == index_.end() ? nullptr : &voxels_[found->second];
}

Voxel* VoxelMap::Find(std::uint64_t key) {
  const auto found = index_.find(key);
  return found == index_.end() ? nullptr : &voxels_[found->second];
}

Voxel& VoxelMap::FindOrAdd(std::uint64_t key) {
  const auto [slot, inserted] = index_.try_emplace(key, 0U);
  if (inserted) {
    if (free_slots_.empty()) {
      slot->second = static_cast<std::uint32_t>(voxels_.size());
      voxels_.emplace_back();
    } else {
      slot->second = free_slots_.back();
      free_slots_.pop_back();
    }
    voxels_[slot->second] = Voxel{};
    voxels_[slot->second].key = key;
  }
  return voxels_[slot->second];
}

void VoxelMap::Erase(std::uint64_t key) {
  const auto found = index_.find(key);
  if (found == index_.end()) return;
  free_slots_.push_back(found->second);
  index_.erase(found);
}

std::vector<std::uint64_t> VoxelMap::Keys() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(index_.size());
  for (const auto& [key, slot] : index_) keys.push_back(key);
  return keys;
}

std::vector<std::uint64_t> VoxelMap::SortedKeys() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(index_.size());
  for (const auto& [key, slot] : index_) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

Eigen::Vector3i VoxelIndex(std::uint64_t key) {
  const auto axis = [](std::uint64_t field) {
    return static_cast<int>(static_cast<std::int64_t>(field & kAxisMask) - kAxisOffset);
  };
  return {axis(key >> 42), axis(key >> 21), axis(key)};
}

std::uint64_t VoxelKeyOfIndex(const Eigen::Vector3i& index) {
  const auto axis = [](int i) { return static_cast<std::uint64_t>(std::int64_t{i} + kAxisOffset) & kAxisMask; };
  return axis(index.x()) << 42 | axis(index.y()) << 21 | axis(index.z());
}

Eigen::Vector3d VoxelCorner(std::uint64_t key, double voxel_m) { return VoxelIndex(key).cast<double>() * voxel_m; }

Eigen::Vector3d Centroid(const Voxel& voxel, double voxel_m) {
  const VoxelSums& sums = voxel.sums;
  const Eigen::Vector3d mean(static_cast<double>(sums.sum[0]), static_cast<double>(sums.sum[1]),
                             static_cast<double>(sums.sum[2]));
  return VoxelCorner(voxel.key, voxel_m) + mean / (static_cast<double>(sums.count) * kSumUnitsPerMetre);
}

Eigen::Vector3d MeanView(const VoxelSums& sums) {
  const Eigen::Vector3d view(static_cast<double>(sums.view[0]), static_cast<double>(sums.view[1]),
                             static_cast<double>(sums.view[2]));
  const double norm = view.norm();
  return norm > 0.0 ? Eigen::Vector3d(view / norm) : Eigen::Vector3d::Zero();
}

std::vector<Eigen::Vector3i> SphereOffsets(double rings) {
  std::vector<Eigen::Vector3i> offsets;
  const int reach = static_cast<int>(std::ceil(rings));
  for (int dx = -reach; dx <= reach; ++dx) {
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dz = -reach; dz <= reach; ++dz) {
        if ((dx != 0 || dy != 0 || dz != 0) && dx * dx + dy * dy + dz * dz <= rings * rings + 1e-9) {
          offsets.emplace_back(dx, dy, dz);
        }
      }
    }
  }
  return offsets;
}

void PointSums::Add(const Voxel& voxel, double voxel_m) {
  const VoxelSums& sums = voxel.sums;
  const double n = static_cast<double>(sums.count);
  const Eigen::Vector3d shift = VoxelCorner(voxel.key, voxel_m) - origin;
  const Eigen::Vector3d local = Eigen::Vector3d(static_cast<double>(sums.sum[0]), static_cast<double>(sums.sum[1]),
                                                static_cast<double>(sums.sum[2])) /
                                kSumUnitsPerMetre;
  Eigen::Matrix3d local_outer;
  const double scale = kSumUnitsPerMetre * kSumUnitsPerMetre;
  local_outer << static_cast<double>(sums.outer[0]), static_cast<double>(sums.outer[1]),
      static_cast<double>(sums.outer[2]), static_cast<double>(sums.outer[1]), static_cast<double>(sums.outer[3]),
      static_cast<double>(sums.outer[4]), static_cast<double>(sums.outer[2]), static_cast<double>(sums.outer[4]),
      static_cast<double>(sums.outer[5]);
  local_outer /= scale;
  // Σ (q + shift)(q + shift)ᵀ
  outer += local_outer + local * shift.transpose() + shift * local.transpose() + n * shift * shift.transpose();
  sum += local + n * shift;
  count += n;
  view += Eigen::Vector3d(static_cast<double>(sums.view[0]), static_cast<double>(sums.view[1]),
                          static_cast<double>(sums.view[2]));
}

Eigen::Matrix3d PointSums::Covariance() const {
  const Eigen::Vector3d mean = sum / count;
  return outer / count - mean * mean.transpose();
}

}  // namespace vantage::thermal_model
