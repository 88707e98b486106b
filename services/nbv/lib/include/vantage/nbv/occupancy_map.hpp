#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

struct OccupancyMapSettings {
  double resolution_m = 0.4;
  // Each scan is kept, downsampled to this voxel, so the octree can be rebuilt at a finer resolution (MEP phase);
  // it must stay below the finest resolution used.
  double stored_point_voxel_m = 0.05;
  // Obstacles for the down-projection are kept at this 2D cell size from the points themselves: a 0.4 m voxel
  // would close a 1 m door to a 0.32 m-radius robot.
  double obstacle_cell_m = 0.1;
  double obstacle_min_z_m = 0.1;     // a little above the floor (z = 0), so floor points are no obstacle
  double obstacle_max_z_m = 1.5;     // robot height
  double roi_trim_fraction = 0.001;  // occupied voxels ignored per side when bounding the ROI (stray returns)

  // Empty when every field is within its range; else the first that is not. A snapshot's settings are checked too.
  std::optional<std::string> Validate() const;
};

struct Hash2i {
  std::size_t operator()(const Eigen::Vector2i& cell) const {
    return static_cast<std::size_t>(cell.x()) * 73856093u ^ static_cast<std::size_t>(cell.y()) * 19349669u;
  }
};

// Axis-aligned region of interest: where unknown space can be inside the building.
struct RegionOfInterest {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool empty() const { return (max.array() <= min.array()).any(); }
};

// The mission's occupancy map (BIMBot Algorithm 2, lines 1-4): an OctoMap OcTree fed with every registered scan from
// its scanner origin. Unknown = `search()` returns null. Keeps the scans so it can be rebuilt at another resolution.
// Throws std::invalid_argument unless `resolution_m` is a map voxel NbvSettings allows (0.02 to 2 m).
void CheckResolution(double resolution_m);

class OccupancyMap {
 public:
  explicit OccupancyMap(OccupancyMapSettings settings = {});

  // Inserts mission-frame points measured from `origin` (the scanner centre, mission frame). Rays longer than
  // `max_range_m` only clear space up to that range.
  void InsertScan(const PointCloud& mission_points, const Eigen::Vector3d& origin, double max_range_m);
  // Rebuilds the octree from the stored scans when the resolution changes (structural -> MEP phase), or switches to
  // the prepared one at once.
  void SetResolution(double resolution_m);
  // Keeps a second octree at `resolution_m` up to date beside the current one (each scan goes into both), so the
  // switch to the MEP phase costs nothing then instead of a rebuild from every stored scan.
  void PrepareResolution(double resolution_m);

  const octomap::OcTree& tree() const { return *tree_; }
  double resolution_m() const { return settings_.resolution_m; }
  std::size_t scan_count() const { return scans_.size(); }
  std::vector<ScanViewpoint> Viewpoints() const;
  const OccupancyMapSettings& settings() const { return settings_; }
  // 2D cells (edge `obstacle_cell_m`, cell = floor(xy / edge)) holding a measured point within the robot's height band.
  const std::unordered_set<Eigen::Vector2i, Hash2i>& obstacle_cells() const { return obstacle_cells_; }

  // The region grown from sensed space: the bounding box of the occupied voxels (trimmed of stray returns), which
  // for a building runs from the floor layer to the ceiling layer and wall to wall. Unknown space outside it cannot
  // be inside the building as sensed so far; it grows as scans see further.
  RegionOfInterest ComputeRegionOfInterest() const;
  // Dense snapshot of the octree over the ROI (voxel-aligned with the octree), with the scans' viewpoints and, when a
  // finer octree is kept beside it, the robot's height band from that one.
  VoxelGrid Snapshot(const RegionOfInterest& roi) const;

  // The whole map (settings, both octrees with every node's log-odds, the stored scans, the obstacle cells) as one
  // zstd-compressed blob, and back: a map read back equals the one written, so the scans inserted after it and the
  // plans made on it come out as they would have without the round trip (occupancy_map_io.cpp).
  std::string Serialize() const;
  // Throws std::runtime_error naming what is wrong with a truncated, corrupt or oversized blob.
  static OccupancyMap Deserialize(const std::string& bytes, std::uint64_t max_raw_bytes = 1ull << 31);

 private:
  struct StoredScan {
    octomap::Pointcloud points;
    octomap::point3d origin;
    double max_range_m;
    double min_elevation_deg;
    double max_elevation_deg;
  };
  static void Insert(octomap::OcTree& tree, const StoredScan& scan);
  static VoxelGrid SnapshotOf(const octomap::OcTree& tree, const RegionOfInterest& roi);

  OccupancyMapSettings settings_;
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<octomap::OcTree> prepared_;  // null, or at prepared_resolution_m_
  double prepared_resolution_m_ = 0.0;
  std::vector<StoredScan> scans_;
  std::unordered_set<Eigen::Vector2i, Hash2i> obstacle_cells_;
};

}  // namespace vantage::nbv
