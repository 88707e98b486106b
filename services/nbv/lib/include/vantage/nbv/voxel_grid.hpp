#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace vantage::nbv {

enum class VoxelState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

// Where a scan was taken from and what it could see: its range limit and the elevations its points span.
struct ScanViewpoint {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double max_range_m = 70.0;
  double min_elevation_deg = -90.0;
  double max_elevation_deg = 90.0;
};

// A dense, read-only snapshot of the occupancy octree over the region of interest, so candidates can be ray-cast
// in parallel with array lookups instead of octree searches. Voxel (i, j, k) spans
// [min_corner + (i, j, k) * resolution, min_corner + (i + 1, j + 1, k + 1) * resolution).
struct VoxelGrid {
  Eigen::Vector3d min_corner = Eigen::Vector3d::Zero();
  double resolution_m = 0.4;
  Eigen::Vector3i size = Eigen::Vector3i::Zero();
  std::vector<VoxelState> states;  // x fastest, then y, then z
  // The scans the map holds: where the base stood (the down-projection needs it under the scanner's blind cone).
  std::vector<ScanViewpoint> viewpoints;
  // The robot's height band from the map's finer octree (the MEP one, kept beside the 0.4 m one), when it has one:
  // the down-projection reads free space from it, since a 0.4 m voxel is free once rays crossed any part of it, and
  // one beside a shelf can reach 0.25 m into the shelf. Null when the map has none.
  std::shared_ptr<const VoxelGrid> fine_band;

  bool Contains(const Eigen::Vector3i& voxel) const {
    return (voxel.array() >= 0).all() && (voxel.array() < size.array()).all();
  }
  std::size_t Index(const Eigen::Vector3i& voxel) const {
    return static_cast<std::size_t>(voxel.x()) +
           static_cast<std::size_t>(size.x()) *
               (static_cast<std::size_t>(voxel.y()) + static_cast<std::size_t>(size.y()) * voxel.z());
  }
  VoxelState At(const Eigen::Vector3i& voxel) const { return states[Index(voxel)]; }
  Eigen::Vector3i VoxelAt(const Eigen::Vector3d& point) const {
    return ((point - min_corner) / resolution_m).array().floor().cast<int>();
  }
  Eigen::Vector3d CentreOf(const Eigen::Vector3i& voxel) const {
    return min_corner + (voxel.cast<double>().array() + 0.5).matrix() * resolution_m;
  }
  Eigen::Vector3d MaxCorner() const { return min_corner + size.cast<double>() * resolution_m; }
  std::size_t CountState(VoxelState state) const;
};

}  // namespace vantage::nbv
