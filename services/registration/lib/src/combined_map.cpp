#include "vantage/registration/combined_map.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include "vantage/geometry/kdtree.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/geometry/voxel_key.hpp"

namespace vantage::registration {
namespace {

constexpr std::size_t kCropBlock = 1 << 16;

}  // namespace

double SurfaceShare(const std::vector<Eigen::Vector3d>& points, double voxel_m, const NormalSettings& normals) {
  const std::vector<Eigen::Vector3d> sampled = VoxelSample(points, voxel_m);
  if (sampled.empty()) return 0.0;
  const PointKdTree tree(sampled);
  const std::vector<Eigen::Vector3d> estimated = EstimateNormals(sampled, tree, normals);
  const auto surfaces = std::count_if(estimated.begin(), estimated.end(), [](const auto& n) { return !n.isZero(); });
  return static_cast<double>(surfaces) / static_cast<double>(sampled.size());
}

double ChooseMapVoxel(const std::vector<Eigen::Vector3d>& points, const CombinedMapSettings& settings) {
  for (const double factor : settings.voxel_factors) {
    const double voxel_m = settings.voxel_m * factor;
    const double share = SurfaceShare(points, voxel_m, settings.normals);
    spdlog::info("event=map_voxel_candidate voxel_m={:.3f} surface_share={:.3f}", voxel_m, share);
    if (share >= settings.min_surface_share) return voxel_m;
  }
  return settings.voxel_factors.empty() ? settings.voxel_m : settings.voxel_m * settings.voxel_factors.back();
}

void CombinedMap::Put(const std::string& scan_id, const PointCloud& scanner_points,
                      const Eigen::Isometry3d& scanner_pose) {
  if (scans_.empty() && !settings_.voxel_factors.empty()) {
    // The first scan fixes the map's sampling for the mission (logged once); later scans, and a rebuild after a
    // restart (the reference is put first), keep it.
    settings_.voxel_m = ChooseMapVoxel(scanner_points.points, settings_);
    settings_.voxel_factors.clear();
    spdlog::info("event=map_voxel voxel_m={:.3f}", settings_.voxel_m);
  }
  Scan scan;
  scan.points = VoxelSample(Transformed(scanner_points, scanner_pose).points, settings_.voxel_m);
  scan.pose = scanner_pose;
  {
    const PointKdTree tree(scan.points);
    scan.normals = EstimateNormals(scan.points, tree, settings_.normals);
  }
  OrientTowardViewpoint(scan.points, scanner_pose.translation(), scan.normals);
  const bool added = !Has(scan_id);
  if (added) order_.push_back(scan_id);
  Scan& stored = scans_[scan_id] = std::move(scan);
  if (!added) {
    merged_valid_ = false;
  } else if (merged_valid_) {
    // A new scan comes last in insertion order, so merging it now gives what a rebuild would.
    merged_ids_.push_back(scan_id);
    Merge(stored, static_cast<std::uint32_t>(merged_ids_.size() - 1), merged_voxels_, merged_);
  }
}

void CombinedMap::Merge(const Scan& scan, std::uint32_t slot, absl::flat_hash_set<std::uint64_t>& occupied,
                        std::vector<MergedPoint>& merged) const {
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (scan.normals[i].isZero()) continue;  // ICP could not use it
    if (!occupied.insert(PackedVoxelKey(scan.points[i], settings_.voxel_m)).second) continue;
    merged.emplace_back(slot, static_cast<std::uint32_t>(i));
  }
}

void CombinedMap::RefreshMerged() const {
  if (merged_valid_) return;
  merged_ids_.clear();
  merged_voxels_.clear();
  merged_.clear();
  for (const std::string& id : order_) {
    const auto found = scans_.find(id);
    if (found == scans_.end()) continue;
    merged_ids_.push_back(id);
    Merge(found->second, static_cast<std::uint32_t>(merged_ids_.size() - 1), merged_voxels_, merged_);
  }
  merged_valid_ = true;
}

void CombinedMap::SetPose(const std::string& scan_id, const Eigen::Isometry3d& scanner_pose) {
  Scan& scan = scans_.at(scan_id);
  const Eigen::Isometry3d motion = scanner_pose * scan.pose.inverse();
  for (Eigen::Vector3d& p : scan.points) p = motion * p;
  for (Eigen::Vector3d& n : scan.normals) n = motion.linear() * n;
  scan.pose = scanner_pose;
  merged_valid_ = false;
}

std::vector<std::string> CombinedMap::ScanIds() const {
  std::vector<std::string> ids;
  for (const std::string& id : order_) {
    if (Has(id)) ids.push_back(id);
  }
  return ids;
}

std::size_t CombinedMap::PointCount() const {
  std::size_t count = 0;
  for (const auto& [id, scan] : scans_) count += scan.points.size();
  return count;
}

MapCrop CombinedMap::Crop(const Eigen::Vector3d& center, double radius_m,
                          const std::vector<std::string>& scan_ids) const {
  const double radius_squared = radius_m * radius_m;
  const auto within = [&](const Eigen::Vector3d& p) {
    return (p.head<2>() - center.head<2>()).squaredNorm() <= radius_squared;
  };
  // Over every scan of the map, the merged map serves; over a subset, the subset is merged here.
  bool every_scan = scan_ids.empty();
  if (!every_scan) {
    every_scan = std::all_of(order_.begin(), order_.end(), [&](const std::string& id) {
      return !Has(id) || std::find(scan_ids.begin(), scan_ids.end(), id) != scan_ids.end();
    });
  }
  std::vector<std::string> subset_ids;
  std::vector<MergedPoint> subset;
  if (every_scan) {
    RefreshMerged();
  } else {
    absl::flat_hash_set<std::uint64_t> occupied;
    for (const std::string& id : order_) {
      const auto found = scans_.find(id);
      if (found == scans_.end() || std::find(scan_ids.begin(), scan_ids.end(), id) == scan_ids.end()) continue;
      subset_ids.push_back(id);
      Merge(found->second, static_cast<std::uint32_t>(subset_ids.size() - 1), occupied, subset);
    }
  }
  const std::vector<std::string>& ids = every_scan ? merged_ids_ : subset_ids;
  const std::vector<MergedPoint>& merged = every_scan ? merged_ : subset;
  std::vector<const Scan*> slots;
  for (const std::string& id : ids) slots.push_back(&scans_.at(id));
  // Two passes, in parallel: which points are inside (and so where each block writes), then the copy into vectors
  // sized once — growing them point by point cost more than the test itself on a million-point crop.
  const std::size_t blocks = std::max<std::size_t>(1, merged.size() / kCropBlock + 1);
  std::vector<std::size_t> inside(blocks + 1, 0);
  std::vector<std::uint8_t> keep(merged.size());
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    const std::size_t end = std::min(merged.size(), (b + 1) * kCropBlock);
    std::size_t count = 0;  // local: neighbouring blocks' counters share a cache line
    for (std::size_t i = b * kCropBlock; i < end; ++i) {
      keep[i] = within(slots[merged[i].first]->points[merged[i].second]);
      count += keep[i];
    }
    inside[b + 1] = count;
  });
  for (std::size_t b = 0; b < blocks; ++b) inside[b + 1] += inside[b];
  MapCrop crop;
  crop.points.resize(inside[blocks]);
  crop.normals.resize(inside[blocks]);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    const std::size_t end = std::min(merged.size(), (b + 1) * kCropBlock);
    std::size_t out = inside[b];
    for (std::size_t i = b * kCropBlock; i < end; ++i) {
      if (!keep[i]) continue;
      const Scan& scan = *slots[merged[i].first];
      crop.points[out] = scan.points[merged[i].second];
      crop.normals[out] = scan.normals[merged[i].second];
      ++out;
    }
  });
  return crop;
}

}  // namespace vantage::registration
