#pragma once

#include <cstddef>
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
  std::size_t FreeCount() const;

  // Free only where the whole square of half side `half_side_m` around the cell centre is free: where a body of that
  // size can stand, whatever it turns to when it fits in the square.
  FloorGrid Eroded(double half_side_m) const;
  // The free cells 4-connected to the one containing (x, y); none when that cell is blocked.
  FloorGrid ReachableFrom(double x_m, double y_m) const;
};

}  // namespace vantage::sim
