#pragma once

#include <string>

#include "vantage/geometry/point_cloud.hpp"

namespace vantage::replay {

// Reads plain text scans, one point per line: `x y z` and optionally more columns, of which the fourth is taken as
// intensity when every line has one. Separators are spaces, tabs or commas; blank lines and lines starting with '#'
// or "//" are skipped, as is a lone point count on the first line (PTS style). Throws std::runtime_error naming the
// file and line of anything else.
PointCloud ReadXyzText(const std::string& path);

}  // namespace vantage::replay
