#include "vantage/registration/combined_map.hpp"

#include <algorithm>
#include <unordered_set>

#include "vantage/common/point_cloud_ops.hpp"
#include "vantage/registration/kdtree.hpp"

namespace vantage::registration {

void CombinedMap::Put(const std::string& scan_id, const PointCloud& scanner_points,
                      const Eigen::Isometry3d& scanner_pose) {
  const PointCloud sparse = VoxelDownsample(Transformed(scanner_points, scanner_pose), settings_.voxel_m);
  Scan scan;
  scan.points = sparse.points;
  scan.pose = scanner_pose;
  {
    const PointKdTree tree(scan.points);
    scan.normals = EstimateNormals(scan.points, tree, settings_.normals);
  }
  OrientTowardViewpoint(scan.points, scanner_pose.translation(), scan.normals);
  if (!Has(scan_id)) order_.push_back(scan_id);
  scans_[scan_id] = std::move(scan);
}

void CombinedMap::SetPose(const std::string& scan_id, const Eigen::Isometry3d& scanner_pose) {
  Scan& scan = scans_.at(scan_id);
  const Eigen::Isometry3d motion = scanner_pose * scan.pose.inverse();
  for (Eigen::Vector3d& p : scan.points) p = motion * p;
  for (Eigen::Vector3d& n : scan.normals) n = motion.linear() * n;
  scan.pose = scanner_pose;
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
  MapCrop crop;
  std::unordered_set<Eigen::Vector3i, VoxelHash> occupied;
  const double radius_squared = radius_m * radius_m;
  for (const std::string& id : order_) {
    const auto found = scans_.find(id);
    if (found == scans_.end()) continue;
    if (!scan_ids.empty() && std::find(scan_ids.begin(), scan_ids.end(), id) == scan_ids.end()) continue;
    const Scan& scan = found->second;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
      const Eigen::Vector3d& p = scan.points[i];
      if ((p.head<2>() - center.head<2>()).squaredNorm() > radius_squared) continue;
      if (scan.normals[i].isZero()) continue;  // ICP could not use it
      if (!occupied.insert(VoxelOf(p, settings_.voxel_m)).second) continue;
      crop.points.push_back(p);
      crop.normals.push_back(scan.normals[i]);
    }
  }
  return crop;
}

}  // namespace vantage::registration
