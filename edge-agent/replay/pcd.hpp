#pragma once

#include <string>

#include "vantage/geometry/point_cloud.hpp"

namespace vantage::replay {

// Reads a PCD file with PCL (every variant: DATA ascii, binary or binary_compressed, versions .5 and 0.7, fields of any
// SIZE/TYPE/COUNT); keeps x y z and `intensity` when present. Points with a non-finite coordinate (the holes of
// organized clouds) are dropped. Throws std::runtime_error naming the file.
PointCloud ReadPcd(const std::string& path);

}  // namespace vantage::replay
