#include "sim/floor_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vantage::sim {

FloorGrid FloorGrid::Blocked(double min_x_m, double min_y_m, double max_x_m, double max_y_m, double resolution_m) {
  FloorGrid grid;
  grid.origin_x_m = min_x_m;
  grid.origin_y_m = min_y_m;
  grid.resolution_m = resolution_m;
  grid.width = static_cast<int>(std::ceil((max_x_m - min_x_m) / resolution_m));
  grid.height = static_cast<int>(std::ceil((max_y_m - min_y_m) / resolution_m));
  grid.free.assign(static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height), 0);
  return grid;
}

void FloorGrid::Mark(double min_x_m, double min_y_m, double max_x_m, double max_y_m, bool is_free) {
  // Cell i covers [origin + i r, origin + (i + 1) r); its centre is inside the rectangle for these i.
  const int x0 = std::max(0, static_cast<int>(std::ceil((min_x_m - origin_x_m) / resolution_m - 0.5)));
  const int x1 = std::min(width - 1, static_cast<int>(std::floor((max_x_m - origin_x_m) / resolution_m - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::ceil((min_y_m - origin_y_m) / resolution_m - 0.5)));
  const int y1 = std::min(height - 1, static_cast<int>(std::floor((max_y_m - origin_y_m) / resolution_m - 0.5)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) free[static_cast<std::size_t>(y) * width + x] = is_free ? 1 : 0;
  }
}

bool FloorGrid::IsFree(double x_m, double y_m) const {
  const int x = static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m));
  const int y = static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m));
  if (x < 0 || y < 0 || x >= width || y >= height) return false;
  return free[static_cast<std::size_t>(y) * width + x] != 0;
}

}  // namespace vantage::sim
