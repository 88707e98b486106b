#pragma once

#include <string>

#include "vantage/geometry/point_cloud.hpp"

namespace vantage::replay {

// Reads a PCD file (PCL's format, versions .5 and 0.7): DATA ascii or binary, fields of any SIZE/TYPE/COUNT; keeps x y
// z and `intensity` when present. Points with a non-finite coordinate (the holes of organized clouds) are dropped.
// binary_compressed is refused. Throws std::runtime_error naming the file and the header line or point.
PointCloud ReadPcd(const std::string& path);

}  // namespace vantage::replay
