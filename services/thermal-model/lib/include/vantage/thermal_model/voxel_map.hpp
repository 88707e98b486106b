#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <absl/container/flat_hash_map.h>
#include <Eigen/Core>

namespace vantage::thermal_model {

// A voxel's points as exact fixed-point sums (micrometres from the voxel's corner): adding a scan and subtracting it
// again restores the sums bit for bit, and the sums do not depend on the order scans came in, so an incremental map
// equals one built from scratch. The centroid and the covariance follow in O(1).
struct VoxelSums {
  std::int64_t count = 0;
  std::array<std::int64_t, 3> sum{};    // Σ q
  std::array<std::int64_t, 6> outer{};  // Σ q qᵀ as xx, xy, xz, yy, yz, zz
  std::array<std::int64_t, 3> view{};   // Σ unit vector from the point to its scanner, ×kViewUnits
};

inline constexpr double kSumUnitsPerMetre = 1e6;
inline constexpr double kViewUnits = 1e4;

// What the segmentation derived for a voxel; recomputed where the map changed.
struct VoxelAttributes {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d view = Eigen::Vector3d::Zero();  // unit mean direction to the scanners that saw it
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double curvature = 1.0;  // λ₀ / (λ₀ + λ₁ + λ₂) of the neighbourhood
  double mean_neighbour_distance_m = 0.0;
  bool kept = false;  // survived the statistical outlier removal
  bool has_normal = false;
};

struct Voxel {
  std::uint64_t key = 0;
  bool live = false;
  std::uint32_t grown = 0;       // the update that last put this voxel in a region (region growing's "taken")
  std::uint64_t inlier_tag = 0;  // the (update, region) whose RANSAC inlier it last was (plane_support.hpp)
  VoxelSums sums;
  VoxelAttributes attributes;
};

// The mission-wide voxel map: packed voxel key (vantage/geometry/voxel_key.hpp) → voxel. Voxels sit in a dense
// vector; a flat hash maps blocks of 8³ voxels to a dense table of their slots. A neighbourhood look-up then costs one
// array read within a block (and a hash look-up only on entering another block, see VoxelLookup), where one random
// hash probe per neighbour cost ~130 ns on these machines and made up most of an update's time.
class VoxelMap {
 public:
  static constexpr int kBlockBits = 3;
  static constexpr std::uint32_t kNoSlot = 0xffffffffU;
  using BlockSlots = std::array<std::uint32_t, 1U << (3 * kBlockBits)>;

  explicit VoxelMap(double voxel_m) : voxel_m_(voxel_m) {}

  double voxel_m() const { return voxel_m_; }
  std::size_t size() const { return live_; }
  const Voxel* Find(std::uint64_t key) const;
  Voxel* Find(std::uint64_t key);
  Voxel& FindOrAdd(std::uint64_t key);
  void Erase(std::uint64_t key);
  // Every voxel's key, in no particular order.
  std::vector<std::uint64_t> Keys() const;
  // Every voxel's key, ascending (the deterministic order the segmentation visits them in).
  std::vector<std::uint64_t> SortedKeys() const;

  // The block a voxel lies in (packed like a voxel key) and the voxel's place in it.
  static std::uint64_t BlockKey(std::uint64_t key);
  static std::uint32_t SlotInBlock(std::uint64_t key);
  // The block's slots, nullptr when no voxel of it was ever added.
  const BlockSlots* Block(std::uint64_t block_key) const;
  Voxel* AtSlot(std::uint32_t slot) { return &voxels_[slot]; }
  const Voxel* AtSlot(std::uint32_t slot) const { return &voxels_[slot]; }

 private:
  double voxel_m_;
  absl::flat_hash_map<std::uint64_t, std::uint32_t> blocks_;  // block key → index into block_slots_
  std::vector<BlockSlots> block_slots_;
  std::vector<Voxel> voxels_;
  std::vector<std::uint32_t> free_slots_;
  std::size_t live_ = 0;
  std::uint64_t last_block_key_ = ~std::uint64_t{0};
  std::uint32_t last_block_ = 0;
};

// Look-ups into a VoxelMap that remember the last block of each parity (the 2×2×2 blocks a neighbourhood straddles
// never share one), so sweeping neighbourhoods in space touches the block hash rarely. One per thread; valid while no
// block is added to the map. MapType is VoxelMap or const VoxelMap.
template <typename MapType>
class BasicVoxelLookup {
 public:
  explicit BasicVoxelLookup(MapType& map) : map_(&map) {}
  auto Find(std::uint64_t key) -> decltype(std::declval<MapType&>().AtSlot(0)) {
    const std::uint64_t block = VoxelMap::BlockKey(key);
    Cached& cached = cache_[(block >> 42 & 1) << 2 | (block >> 21 & 1) << 1 | (block & 1)];
    if (cached.block != block) {
      cached.block = block;
      cached.slots = map_->Block(block);
    }
    if (cached.slots == nullptr) return nullptr;
    const std::uint32_t slot = (*cached.slots)[VoxelMap::SlotInBlock(key)];
    return slot == VoxelMap::kNoSlot ? nullptr : map_->AtSlot(slot);
  }

 private:
  struct Cached {
    std::uint64_t block = ~std::uint64_t{0};
    const VoxelMap::BlockSlots* slots = nullptr;
  };
  MapType* map_;
  std::array<Cached, 8> cache_{};
};
using VoxelLookup = BasicVoxelLookup<VoxelMap>;
using ConstVoxelLookup = BasicVoxelLookup<const VoxelMap>;

// Packed keys ↔ voxel indexes (the index of the voxel [i·s, (i+1)·s) per axis).
Eigen::Vector3i VoxelIndex(std::uint64_t key);
std::uint64_t VoxelKeyOfIndex(const Eigen::Vector3i& index);
// The key of the voxel `dx, dy, dz` voxels away (no axis wraps within a mission's 40 km).
inline std::uint64_t NeighbourKey(std::uint64_t key, int dx, int dy, int dz) {
  const auto shift = static_cast<std::uint64_t>((static_cast<std::int64_t>(dx) << 42) +
                                                (static_cast<std::int64_t>(dy) << 21) + static_cast<std::int64_t>(dz));
  return key + shift;
}
Eigen::Vector3d VoxelCorner(std::uint64_t key, double voxel_m);
Eigen::Vector3d Centroid(const Voxel& voxel, double voxel_m);
Eigen::Vector3d MeanView(const VoxelSums& sums);

// Offsets (dx, dy, dz) within `rings` voxels (Euclidean, centre to centre), the centre excluded.
std::vector<Eigen::Vector3i> SphereOffsets(double rings);

// Point sums in double about a chosen origin, to merge voxels into a plane fit.
struct PointSums {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double count = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  Eigen::Vector3d view = Eigen::Vector3d::Zero();

  void Add(const Voxel& voxel, double voxel_m);
  Eigen::Vector3d Mean() const { return origin + sum / count; }
  Eigen::Matrix3d Covariance() const;
};

}  // namespace vantage::thermal_model
