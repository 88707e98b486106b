#pragma once

#include <string>
#include <unordered_set>
#include <vector>

#include "mission/lib/mission_records.hpp"
#include "vantage/geometry/point_cloud.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"

namespace vantage::mission {

// The mission's combined map: one point per voxel over the registered scans in sequence order, the first one seen
// (like VoxelDownsample over the concatenation), in the mission frame. Built scan by scan so a caller can stream it
// without holding it whole; the export and the dashboard's map both read it here.
class CombinedCloud {
 public:
  CombinedCloud(ChunkSource& chunks, std::vector<RegisteredScan> scans, double voxel_m);

  // The next scan's points that fall in voxels no earlier scan filled; false once every scan is done. Intensities
  // are present in every part, or in none, as the first scan decides (a later scan without them gets zeros).
  bool Next(PointCloud& new_points);

 private:
  ChunkSource& chunks_;
  std::vector<RegisteredScan> scans_;
  double voxel_m_;
  std::size_t next_scan_ = 0;
  std::unordered_set<Eigen::Vector3i, VoxelHash> occupied_;
  int with_intensity_ = -1;  // -1 until the first scan decides
};

}  // namespace vantage::mission
