#pragma once

#include <string>

#include "vantage/common/point_cloud.hpp"

namespace vantage::registration {

// Reads a PLY point cloud: binary little-endian or ASCII, vertex x y z as float or double, and an intensity-like
// scalar (`intensity` or `scalar_intensity`) when present. Throws std::runtime_error naming the problem.
PointCloud ReadPly(const std::string& path);

}  // namespace vantage::registration
