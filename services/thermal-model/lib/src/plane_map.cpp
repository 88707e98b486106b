#include "vantage/thermal_model/plane_map.hpp"

#include <chrono>
#include <cmath>

#include "plane_map_state.hpp"
#include "vantage/geometry/angles.hpp"
#include "vantage/thermal_model/voxel_filter.hpp"

namespace vantage::thermal_model {
namespace {

bool MovedEnough(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, const PlaneMapSettings& settings) {
  const Eigen::Isometry3d delta = from.inverse() * to;
  const double angle_deg = Degrees(Eigen::AngleAxisd(delta.rotation()).angle());
  return delta.translation().norm() > settings.pose_follow_m || angle_deg > settings.pose_follow_deg;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PlaneMap::PlaneMap(PlaneMapSettings settings) : state_(std::make_unique<PlaneMapState>(settings)) {}
PlaneMap::~PlaneMap() = default;
PlaneMap::PlaneMap(PlaneMap&&) noexcept = default;
PlaneMap& PlaneMap::operator=(PlaneMap&&) noexcept = default;

PlaneUpdateStats PlaneMap::AddScan(const std::string& scan_id, const Eigen::Isometry3d& pose,
                                   const PointCloud& scanner_points) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> changed;
  const auto existing = state_->scans.find(scan_id);
  if (existing != state_->scans.end()) {
    AccumulateScan(state_->voxels, existing->second.points, existing->second.pose, -1, changed);
  } else {
    state_->order.push_back(scan_id);
  }
  MapScan& scan = state_->scans[scan_id];
  // Half the map's voxel: each map voxel of a surface then holds several of the scan's points, so its covariance
  // (and the normals and plane fits built from it) sees the surface, not one averaged point.
  scan.points = VoxelFilter(scanner_points.points, state_->settings.voxel_size_m / 2.0);
  scan.pose = pose;
  AccumulateScan(state_->voxels, scan.points, scan.pose, +1, changed);
  const double filter_s = SecondsSince(start);
  PlaneUpdateStats stats = UpdateSegmentation(*state_, std::move(changed));
  stats.filter_s = filter_s;
  stats.time_s = SecondsSince(start);  // the filter and the voxel sums included
  return stats;
}

PlaneUpdateStats PlaneMap::UpdatePoses(const std::vector<std::pair<std::string, Eigen::Isometry3d>>& poses,
                                       std::vector<std::string>* missing) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> changed;
  for (const auto& [scan_id, pose] : poses) {
    const auto found = state_->scans.find(scan_id);
    if (found == state_->scans.end()) {
      if (missing != nullptr) missing->push_back(scan_id);
      continue;
    }
    MapScan& scan = found->second;
    if (!MovedEnough(scan.pose, pose, state_->settings)) continue;
    AccumulateScan(state_->voxels, scan.points, scan.pose, -1, changed);
    scan.pose = pose;
    AccumulateScan(state_->voxels, scan.points, scan.pose, +1, changed);
  }
  if (changed.empty()) {
    PlaneUpdateStats stats;
    stats.planes = state_->planes.size();
    stats.voxels = state_->voxels.size();
    stats.time_s = SecondsSince(start);
    return stats;
  }
  const double filter_s = SecondsSince(start);
  PlaneUpdateStats stats = UpdateSegmentation(*state_, std::move(changed));
  stats.filter_s = filter_s;
  stats.time_s = SecondsSince(start);
  return stats;
}

bool PlaneMap::HasScan(const std::string& scan_id) const { return state_->scans.contains(scan_id); }
std::vector<std::string> PlaneMap::ScanIds() const { return state_->order; }
const std::vector<Plane>& PlaneMap::Planes() const { return state_->planes; }
const PlaneMapSettings& PlaneMap::settings() const { return state_->settings; }

}  // namespace vantage::thermal_model
