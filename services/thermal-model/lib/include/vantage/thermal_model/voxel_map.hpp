#pragma once

#include <array>
#include <cstdint>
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
  VoxelSums sums;
  VoxelAttributes attributes;
};

// The mission-wide voxel map: packed voxel key (vantage/geometry/voxel_key.hpp) → voxel. Voxels sit in a dense vector
// behind a flat hash of 12-byte entries, so the neighbourhood look-ups of the outlier removal and the normals hit a
// small table.
class VoxelMap {
 public:
  explicit VoxelMap(double voxel_m) : voxel_m_(voxel_m) {}

  double voxel_m() const { return voxel_m_; }
  std::size_t size() const { return index_.size(); }
  const Voxel* Find(std::uint64_t key) const;
  Voxel* Find(std::uint64_t key);
  Voxel& FindOrAdd(std::uint64_t key);
  void Erase(std::uint64_t key);
  // Every voxel's key, in no particular order.
  std::vector<std::uint64_t> Keys() const;
  // Every voxel's key, ascending (the deterministic order the segmentation visits them in).
  std::vector<std::uint64_t> SortedKeys() const;

 private:
  double voxel_m_;
  absl::flat_hash_map<std::uint64_t, std::uint32_t> index_;
  std::vector<Voxel> voxels_;
  std::vector<std::uint32_t> free_slots_;
};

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
