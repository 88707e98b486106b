#include "vantage/thermal_model/voxel_map.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vantage::thermal_model {
namespace {

constexpr std::int64_t kAxisOffset = std::int64_t{1} << 20;
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << 21) - 1;

}  // namespace

std::uint64_t VoxelMap::BlockKey(std::uint64_t key) {
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  return ((key >> 42 & kMask) >> kBlockBits) << 42 | ((key >> 21 & kMask) >> kBlockBits) << 21 |
         ((key & kMask) >> kBlockBits);
}

std::uint32_t VoxelMap::SlotInBlock(std::uint64_t key) {
  constexpr std::uint64_t kLocal = (std::uint64_t{1} << kBlockBits) - 1;
  return static_cast<std::uint32_t>((key >> 42 & kLocal) << (2 * kBlockBits) | (key >> 21 & kLocal) << kBlockBits |
                                    (key & kLocal));
}

const VoxelMap::BlockSlots* VoxelMap::Block(std::uint64_t block_key) const {
  const auto found = blocks_.find(block_key);
  return found == blocks_.end() ? nullptr : &block_slots_[found->second];
}

const Voxel* VoxelMap::Find(std::uint64_t key) const {
  const BlockSlots* slots = Block(BlockKey(key));
  if (slots == nullptr) return nullptr;
  const std::uint32_t slot = (*slots)[SlotInBlock(key)];
  return slot == kNoSlot ? nullptr : &voxels_[slot];
}

Voxel* VoxelMap::Find(std::uint64_t key) { return const_cast<Voxel*>(std::as_const(*this).Find(key)); }

Voxel& VoxelMap::FindOrAdd(std::uint64_t key) {
  // Keys come sorted (voxel_filter.cpp), so runs share a block: the last one is remembered.
  const std::uint64_t block_key = BlockKey(key);
  if (block_key != last_block_key_) {
    const auto [block, inserted] = blocks_.try_emplace(block_key, 0U);
    if (inserted) {
      block->second = static_cast<std::uint32_t>(block_slots_.size());
      block_slots_.emplace_back();
      block_slots_.back().fill(kNoSlot);
    }
    last_block_key_ = block_key;
    last_block_ = block->second;
  }
  std::uint32_t& slot = block_slots_[last_block_][SlotInBlock(key)];
  if (slot == kNoSlot) {
    if (free_slots_.empty()) {
      slot = static_cast<std::uint32_t>(voxels_.size());
      voxels_.emplace_back();
    } else {
      slot = free_slots_.back();
      free_slots_.pop_back();
    }
    voxels_[slot] = Voxel{};
    voxels_[slot].key = key;
    voxels_[slot].live = true;
    ++live_;
  }
  return voxels_[slot];
}

void VoxelMap::Erase(std::uint64_t key) {
  const auto block = blocks_.find(BlockKey(key));
  if (block == blocks_.end()) return;
  std::uint32_t& slot = block_slots_[block->second][SlotInBlock(key)];
  if (slot == kNoSlot) return;
  voxels_[slot].live = false;
  free_slots_.push_back(slot);
  slot = kNoSlot;
  --live_;
}

std::vector<std::uint64_t> VoxelMap::Keys() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(live_);
  for (const Voxel& voxel : voxels_) {
    if (voxel.live) keys.push_back(voxel.key);
  }
  return keys;
}

std::vector<std::uint64_t> VoxelMap::SortedKeys() const {
  std::vector<std::uint64_t> keys = Keys();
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
