#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <absl/container/flat_hash_set.h>

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/registration/normals.hpp"

namespace vantage::registration {

struct CombinedMapSettings {
  double voxel_m = 0.02;  // map point spacing; ICP looks this far beyond its radius (see IcpTarget)
  NormalSettings normals;
  // The sampling fitted to the scanner: the first scan put into an empty map sets the voxel to the finest of
  // voxel_m × voxel_factors at which at least min_surface_share of its samples have a surface normal. A TLS scan is
  // a surface at 2 cm; a spinning lidar's neighbourhoods at 2 cm lie along one ring (no normal) and its normals, and
  // with them ICP and the gate, need the voxel to span its rings. Empty factors: voxel_m as it is.
  std::vector<double> voxel_factors = {1.0, 2.5, 5.0, 10.0};
  // Measured: the simulated TLS lab 0.998 at 2 cm; KITTI's Velodyne 0.47 at 2 cm, 0.67 at 5 cm, 0.84 at 10 cm, 0.91
  // at 20 cm. 0.8 was picked with KITTI in view (at 20 cm its rotation error is 0.30°, at 10 cm 0.24°), so KITTI is
  // not an independent check of this one number.
  double min_surface_share = 0.8;
};

// The share of `points` (sampled at `voxel_m`) with a surface normal, for each factor of ChooseMapVoxel.
double SurfaceShare(const std::vector<Eigen::Vector3d>& points, double voxel_m, const NormalSettings& normals);

// The voxel CombinedMapSettings' rule picks for a scan (scanner or mission frame: only spacings matter).
double ChooseMapVoxel(const std::vector<Eigen::Vector3d>& points, const CombinedMapSettings& settings);

// Map points near the robot, as ICP wants them.
struct MapCrop {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;  // oriented toward the scanner that saw each point
};

// One scan as the map holds it.
struct MapScan {
  std::vector<Eigen::Vector3d> points;                     // mission frame, voxel-downsampled
  std::vector<Eigen::Vector3d> normals;                    // oriented toward the scanner
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // scanner pose, mission frame
};

// A mission's combined map, kept per scan (mission-frame, voxel-downsampled points and their normals) so a scan can
// be replaced when it is re-registered and the map is just the scans a caller names.
//
// Not thread-safe, not even Crop (it refreshes a cache): callers serialize access to a map (the service holds a
// mutex per mission).
class CombinedMap {
 public:
  explicit CombinedMap(CombinedMapSettings settings = {}) : settings_(settings) {}

  // Adds or replaces a scan: `scanner_points` in its scanner frame, placed at `scanner_pose` (mission frame).
  // Normals are estimated in the scan itself, once, so registrations only build a kd-tree.
  void Put(const std::string& scan_id, const PointCloud& scanner_points, const Eigen::Isometry3d& scanner_pose);
  void Remove(const std::string& scan_id) {
    scans_.erase(scan_id);
    merged_valid_ = false;
  }
  // Moves a scan rigidly to a new pose (after pose-graph refinement): no resampling, no new normals.
  void SetPose(const std::string& scan_id, const Eigen::Isometry3d& scanner_pose);
  // The scan's map points; throws std::out_of_range when the map lacks it.
  const MapScan& Get(const std::string& scan_id) const { return scans_.at(scan_id); }
  bool Has(const std::string& scan_id) const { return scans_.count(scan_id) != 0; }
  std::vector<std::string> ScanIds() const;
  std::size_t size() const { return scans_.size(); }
  std::size_t PointCount() const;

  // BIMBot 3.2.4: "a specific volume centered at the robot's current position" — a vertical cylinder of
  // `radius_m` around `center` (all heights), over the named scans (all when `scan_ids` is empty), one point per
  // map voxel where scans overlap, so the crop's size does not grow with the number of scans. Over all scans, the crop
  // filters the merged map (one point per voxel, kept up to date as scans are added; rebuilt after a scan is replaced,
  // moved or removed); over a subset it merges that subset afresh.
  MapCrop Crop(const Eigen::Vector3d& center, double radius_m, const std::vector<std::string>& scan_ids = {}) const;

  // Brings the merged map up to date now rather than in the next Crop: after moving every scan (a refinement), so the
  // next registration does not pay the rebuild (O(map points): ≈ 0.3 s for four 1/16-preset lab scans).
  void Reindex() { RefreshMerged(); }

  const CombinedMapSettings& settings() const { return settings_; }

 private:
  using Scan = MapScan;
  // A point of the merged map: the slot of its scan in `merged_ids_` and its index there.
  using MergedPoint = std::pair<std::uint32_t, std::uint32_t>;

  // Adds the usable points of a scan to the merged map, each unless an earlier scan holds its voxel.
  void Merge(const Scan& scan, std::uint32_t slot, absl::flat_hash_set<std::uint64_t>& occupied,
             std::vector<MergedPoint>& merged) const;
  void RefreshMerged() const;

  CombinedMapSettings settings_;
  std::map<std::string, Scan> scans_;
  std::vector<std::string> order_;  // insertion order, so overlaps resolve the same way every time
  // The merged map, by scan slot and point index (not pointers, so a copied map stays valid).
  mutable bool merged_valid_ = false;
  mutable std::vector<std::string> merged_ids_;
  mutable absl::flat_hash_set<std::uint64_t> merged_voxels_;
  mutable std::vector<MergedPoint> merged_;
};

}  // namespace vantage::registration
