#pragma once

#include <string>

#include "vantage/geometry/point_cloud.hpp"

namespace vantage::replay {

// True for the file names replay takes as scans: .ply, .pcd, and plain text .xyz, .pts, .3d (any letter case).
bool IsScanFile(const std::string& path);
// Reads a scan by its extension; throws std::runtime_error naming the file (and where in it) on bad content.
PointCloud ReadScanFile(const std::string& path);

}  // namespace vantage::replay
