#include "vantage/nbv/occupancy_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/geometry/settings_check.hpp"

namespace vantage::nbv {

std::size_t VoxelGrid::CountState(VoxelState state) const {
  return static_cast<std::size_t>(std::count(states.begin(), states.end(), state));
}

std::optional<std::string> OccupancyMapSettings::Validate() const {
  SettingsCheck check;
  // NbvSettings' bounds for the map voxel; the stored points must stay finer than any voxel the map is rebuilt at.
  check.Range("resolution_m", resolution_m, 0.02, 2.0, "m")
      .Range("stored_point_voxel_m", stored_point_voxel_m, 0.001, 0.5, "m")
      .Range("obstacle_cell_m", obstacle_cell_m, 0.01, 2.0, "m")
      .Range("obstacle_min_z_m", obstacle_min_z_m, -10.0, 10.0, "m")
      .Range("obstacle_max_z_m", obstacle_max_z_m, -10.0, 10.0, "m")
      .Require(obstacle_min_z_m < obstacle_max_z_m, "obstacle_min_z_m must be below obstacle_max_z_m")
      .Range("roi_trim_fraction", roi_trim_fraction, 0.0, 0.25, "(a share per side)");
  return check.error();
}

void CheckResolution(double resolution_m) {
  if (const auto error = SettingsCheck().Range("resolution_m", resolution_m, 0.02, 2.0, "m").error()) {
    throw std::invalid_argument(*error);
  }
}

OccupancyMap::OccupancyMap(OccupancyMapSettings settings)
    : settings_(settings), tree_(std::make_unique<octomap::OcTree>(settings.resolution_m)) {
  if (const auto error = settings_.Validate()) throw std::invalid_argument("occupancy map settings: " + *error);
}

void OccupancyMap::InsertScan(const PointCloud& mission_points, const Eigen::Vector3d& origin, double max_range_m) {
  StoredScan scan;
  const PointCloud kept = VoxelDownsample(mission_points, settings_.stored_point_voxel_m);
  scan.points.reserve(kept.size());
  // The scan's vertical field of view, as its points show it (what the surface estimate needs to know it saw).
  double low = 90.0, high = -90.0;
  for (const Eigen::Vector3d& point : kept.points) {
    const Eigen::Vector3d ray = point - origin;
    const double elevation_deg = std::atan2(ray.z(), ray.head<2>().norm()) * 180.0 / M_PI;
    low = std::min(low, elevation_deg);
    high = std::max(high, elevation_deg);
    scan.points.push_back(static_cast<float>(point.x()), static_cast<float>(point.y()), static_cast<float>(point.z()));
    if (point.z() >= settings_.obstacle_min_z_m && point.z() <= settings_.obstacle_max_z_m) {
      obstacle_cells_.insert((point.head<2>() / settings_.obstacle_cell_m).array().floor().cast<int>().matrix());
    }
  }
  scan.origin =
      octomap::point3d(static_cast<float>(origin.x()), static_cast<float>(origin.y()), static_cast<float>(origin.z()));
  scan.max_range_m = max_range_m > 0.0 ? max_range_m : -1.0;
  scan.min_elevation_deg = kept.points.empty() ? 0.0 : low;
  scan.max_elevation_deg = kept.points.empty() ? 0.0 : high;
  Insert(*tree_, scan);
  if (prepared_) Insert(*prepared_, scan);
  scans_.push_back(std::move(scan));
}

void OccupancyMap::Insert(octomap::OcTree& tree, const StoredScan& scan) {
  // discretize = true ray-casts once per end voxel, not once per point; no bounding-box limit (broken in 1.9.7).
  tree.insertPointCloud(scan.points, scan.origin, scan.max_range_m, /*lazy_eval=*/false, /*discretize=*/true);
}

void OccupancyMap::SetResolution(double resolution_m) {
  CheckResolution(resolution_m);
  if (resolution_m == settings_.resolution_m) return;
  if (prepared_ && prepared_resolution_m_ == resolution_m) {
    std::swap(tree_, prepared_);
    prepared_resolution_m_ = settings_.resolution_m;
    settings_.resolution_m = resolution_m;
    return;
  }
  settings_.resolution_m = resolution_m;
  tree_ = std::make_unique<octomap::OcTree>(resolution_m);
  for (const StoredScan& scan : scans_) Insert(*tree_, scan);
}

void OccupancyMap::PrepareResolution(double resolution_m) {
  CheckResolution(resolution_m);
  if (resolution_m == settings_.resolution_m || (prepared_ && prepared_resolution_m_ == resolution_m)) return;
  prepared_ = std::make_unique<octomap::OcTree>(resolution_m);
  prepared_resolution_m_ = resolution_m;
  for (const StoredScan& scan : scans_) Insert(*prepared_, scan);
}

std::vector<ScanViewpoint> OccupancyMap::Viewpoints() const {
  std::vector<ScanViewpoint> viewpoints;
  for (const StoredScan& scan : scans_) {
    viewpoints.push_back({Eigen::Vector3d(scan.origin.x(), scan.origin.y(), scan.origin.z()),
                          scan.max_range_m > 0.0 ? scan.max_range_m : 1e9, scan.min_elevation_deg,
                          scan.max_elevation_deg});
  }
  return viewpoints;
}

RegionOfInterest OccupancyMap::ComputeRegionOfInterest() const {
  std::vector<double> xs, ys, zs;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    const octomap::point3d centre = it.getCoordinate();
    xs.push_back(centre.x());
    ys.push_back(centre.y());
    zs.push_back(centre.z());
  }
  RegionOfInterest roi;
  if (xs.empty()) return roi;
  const std::size_t trim = static_cast<std::size_t>(static_cast<double>(xs.size()) * settings_.roi_trim_fraction);
  const auto bounds = [trim](std::vector<double>& values) {
    std::nth_element(values.begin(), values.begin() + static_cast<long>(trim), values.end());
    const double low = values[trim];
    std::nth_element(values.begin(), values.end() - 1 - static_cast<long>(trim), values.end());
    return std::pair{low, values[values.size() - 1 - trim]};
  };
  const double half = 0.5 * settings_.resolution_m;
  const auto [x0, x1] = bounds(xs);
  const auto [y0, y1] = bounds(ys);
  const auto [z0, z1] = bounds(zs);
  roi.min = Eigen::Vector3d(x0 - half, y0 - half, z0 - half);
  roi.max = Eigen::Vector3d(x1 + half, y1 + half, z1 + half);
  return roi;
}

VoxelGrid OccupancyMap::Snapshot(const RegionOfInterest& roi) const {
  VoxelGrid grid = SnapshotOf(*tree_, roi);
  grid.viewpoints = Viewpoints();
  if (prepared_ && prepared_resolution_m_ < settings_.resolution_m && !roi.empty()) {
    RegionOfInterest band = roi;
    band.min.z() = std::max(roi.min.z(), settings_.obstacle_min_z_m - prepared_resolution_m_);
    band.max.z() = std::min(roi.max.z(), settings_.obstacle_max_z_m + prepared_resolution_m_);
    if (!band.empty()) grid.fine_band = std::make_shared<const VoxelGrid>(SnapshotOf(*prepared_, band));
  }
  return grid;
}

VoxelGrid OccupancyMap::SnapshotOf(const octomap::OcTree& tree, const RegionOfInterest& roi) {
  const double resolution = tree.getResolution();
  VoxelGrid grid;
  grid.resolution_m = resolution;
  if (roi.empty()) return grid;
  const double half = 0.5 * resolution;
  // Align the grid with the octree's voxels: its corners are voxel corners.
  const octomap::OcTreeKey min_key =
      tree.coordToKey(octomap::point3d(static_cast<float>(roi.min.x() + half), static_cast<float>(roi.min.y() + half),
                                       static_cast<float>(roi.min.z() + half)));
  const octomap::OcTreeKey max_key =
      tree.coordToKey(octomap::point3d(static_cast<float>(roi.max.x() - half), static_cast<float>(roi.max.y() - half),
                                       static_cast<float>(roi.max.z() - half)));
  const octomap::point3d min_centre = tree.keyToCoord(min_key);
  grid.min_corner = Eigen::Vector3d(min_centre.x() - half, min_centre.y() - half, min_centre.z() - half);
  grid.size = Eigen::Vector3i(max_key[0] - min_key[0] + 1, max_key[1] - min_key[1] + 1, max_key[2] - min_key[2] + 1);
  grid.states.assign(static_cast<std::size_t>(grid.size.prod()), VoxelState::kUnknown);

  for (auto it = tree.begin_leafs_bbx(min_key, max_key), end = tree.end_leafs_bbx(); it != end; ++it) {
    const VoxelState state = tree.isNodeOccupied(*it) ? VoxelState::kOccupied : VoxelState::kFree;
    // A pruned leaf covers several voxels: fill all of them that lie in the grid.
    const octomap::point3d centre = it.getCoordinate();
    const double leaf_half = 0.5 * it.getSize();
    const Eigen::Vector3d low(centre.x() - leaf_half + half, centre.y() - leaf_half + half,
                              centre.z() - leaf_half + half);
    const Eigen::Vector3d high(centre.x() + leaf_half - half, centre.y() + leaf_half - half,
                               centre.z() + leaf_half - half);
    const Eigen::Vector3i first = grid.VoxelAt(low).cwiseMax(0);
    const Eigen::Vector3i last = grid.VoxelAt(high).cwiseMin(grid.size - Eigen::Vector3i::Ones());
    for (int z = first.z(); z <= last.z(); ++z)
      for (int y = first.y(); y <= last.y(); ++y)
        for (int x = first.x(); x <= last.x(); ++x) grid.states[grid.Index({x, y, z})] = state;
  }
  return grid;
}

}  // namespace vantage::nbv
