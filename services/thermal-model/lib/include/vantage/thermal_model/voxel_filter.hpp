#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// The voxel filter of the wall-climbing paper (III.B) on one scan, in its scanner frame: the centroid of the scan's
// points in each voxel, in ascending key order. What the map keeps of a scan, so the scan can be taken out at one pose
// and put in at another without its million raw points.
std::vector<Eigen::Vector3f> VoxelFilter(const std::vector<Eigen::Vector3d>& scanner_points, double voxel_m);

// Adds (sign +1) or subtracts (sign −1) a scan's filtered points, placed at `pose`, to the map's voxel sums, each
// with its unit direction to the scanner origin. Voxels whose sums fall to zero points are erased. The keys of every
// voxel touched are appended to `changed` (unsorted, unique per call).
void AccumulateScan(VoxelMap& map, const std::vector<Eigen::Vector3f>& scanner_points, const Eigen::Isometry3d& pose,
                    int sign, std::vector<std::uint64_t>& changed);

}  // namespace vantage::thermal_model
