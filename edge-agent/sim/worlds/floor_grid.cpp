#include "sim/worlds/floor_grid.hpp"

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

std::size_t FloorGrid::FreeCount() const {
  std::size_t count = 0;
  for (std::uint8_t cell : free) count += cell;
  return count;
}

FloorGrid FloorGrid::Eroded(double half_side_m) const {
  // Cells overlapping the square are those within k of the centre cell.
  const int k = std::max(0, static_cast<int>(std::ceil(half_side_m / resolution_m + 0.5 - 1e-9)) - 1);
  // A cell stays free when its window holds no blocked cell: a min filter along rows, then along columns, each from
  // running counts of blocked cells.
  auto erode_1d = [k](const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out, int n, auto index) {
    std::vector<int> blocked_before(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i) blocked_before[i + 1] = blocked_before[i] + (in[index(i)] ? 0 : 1);
    for (int i = 0; i < n; ++i) {
      const int lo = i - k, hi = i + k + 1;
      out[index(i)] = lo >= 0 && hi <= n && blocked_before[hi] - blocked_before[lo] == 0 ? 1 : 0;
    }
  };
  FloorGrid rows = *this, result = *this;
  for (int y = 0; y < height; ++y) {
    erode_1d(free, rows.free, width, [&](int x) { return static_cast<std::size_t>(y) * width + x; });
  }
  for (int x = 0; x < width; ++x) {
    erode_1d(rows.free, result.free, height, [&](int y) { return static_cast<std::size_t>(y) * width + x; });
  }
  return result;
}

FloorGrid FloorGrid::ReachableFrom(double x_m, double y_m) const {
  FloorGrid reached = *this;
  std::fill(reached.free.begin(), reached.free.end(), 0);
  const int x0 = static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m));
  const int y0 = static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m));
  if (x0 < 0 || y0 < 0 || x0 >= width || y0 >= height) return reached;
  std::vector<std::size_t> stack;
  auto visit = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const std::size_t i = static_cast<std::size_t>(y) * width + x;
    if (!free[i] || reached.free[i]) return;
    reached.free[i] = 1;
    stack.push_back(i);
  };
  visit(x0, y0);
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    const int x = static_cast<int>(i % width), y = static_cast<int>(i / width);
    visit(x + 1, y);
    visit(x - 1, y);
    visit(x, y + 1);
    visit(x, y - 1);
  }
  return reached;
}

}  // namespace vantage::sim
