#include "mission/lib/combined_cloud.hpp"

#include "vantage/geometry/pose.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::mission {

CombinedCloud::CombinedCloud(ChunkSource& chunks, std::vector<RegisteredScan> scans, double voxel_m)
    : chunks_(chunks), scans_(std::move(scans)), voxel_m_(voxel_m) {}

bool CombinedCloud::Next(PointCloud& new_points) {
  new_points = PointCloud{};
  if (next_scan_ >= scans_.size()) return false;
  const RegisteredScan& scan = scans_[next_scan_++];
  google::protobuf::RepeatedPtrField<v1::PackedCloud> chunks;
  for (v1::PackedCloud& chunk : chunks_.LoadChunks(scan.scan_id)) *chunks.Add() = std::move(chunk);
  const PointCloud cloud = Transformed(UnpackChunks(chunks), ToIsometry(scan.estimated_pose));
  if (with_intensity_ < 0) with_intensity_ = cloud.has_intensity() ? 1 : 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!occupied_.insert(VoxelOf(cloud.points[i], voxel_m_)).second) continue;
    new_points.points.push_back(cloud.points[i]);
    if (with_intensity_ == 1) new_points.intensities.push_back(cloud.has_intensity() ? cloud.intensities[i] : 0.0f);
  }
  return true;
}

}  // namespace vantage::mission
