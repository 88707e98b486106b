#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace vantage::replay {

// A scanner pose written as text, whitespace- or comma-separated, in one of the layouts real scan archives use:
//   16 numbers  a 4 × 4 homogeneous matrix, row-major;
//   12 numbers  its top 3 × 4 rows (KITTI's poses.txt layout);
//    7 numbers  x y z qw qx qy qz (metres, unit quaternion);
//    6 numbers  x y z roll pitch yaw (metres, degrees; R = Rz(yaw) Ry(pitch) Rx(roll));
//    3 numbers  x y yaw (metres, degrees; planar, z = 0).
// Throws std::runtime_error naming `where` when the count fits none or the rotation is not one.
Eigen::Isometry3d ParsePose(const std::string& text, const std::string& where);
Eigen::Isometry3d ReadPoseFile(const std::string& path);

// One CSV of priors: a header line naming the columns `scan` (a scan's file name, or its name without extension)
// then either `x,y,z,qw,qx,qy,qz` or `x,y,yaw_deg`; one row per scan. In file order, keyed by the `scan` column.
std::vector<std::pair<std::string, Eigen::Isometry3d>> ReadPoseCsv(const std::string& path);

}  // namespace vantage::replay
