#pragma once

#include <cstdint>
#include <vector>

namespace vantage::sim {

// A 2D raster of where the base may stand (floor with nothing on it up to the base's height).
struct FloorGrid {
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double resolution_m = 0.02;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> free;  // row-major, 1 = free

  static FloorGrid Blocked(double min_x_m, double min_y_m, double max_x_m, double max_y_m, double resolution_m);
  // Marks every cell whose centre lies in the rectangle.
  void Mark(double min_x_m, double min_y_m, double max_x_m, double max_y_m, bool is_free);
  bool IsFree(double x_m, double y_m) const;
};

}  // namespace vantage::sim
