#include "eval/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace vantage::eval {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Felzenszwalb & Huttenlocher's 1D squared distance transform of f (in place).
void DistanceTransform1d(std::vector<double>& f) {
  const int n = static_cast<int>(f.size());
  std::vector<double> d(n), z(n + 1);
  std::vector<int> v(n);
  int k = 0;
  int first = 0;
  while (first < n && f[first] == kInfinity) ++first;
  if (first == n) return;  // nothing blocked on this line
  v[0] = first;
  z[0] = -kInfinity;
  z[1] = kInfinity;
  const auto intersection = [&](int q, int r) { return ((f[q] + q * q) - (f[r] + r * r)) / (2.0 * q - 2.0 * r); };
  for (int q = first + 1; q < n; ++q) {
    if (f[q] == kInfinity) continue;  // infinitely far from everything: no parabola
    double s = intersection(q, v[k]);
    while (s <= z[k]) s = intersection(q, v[--k]);  // z[0] = -inf ends the loop
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInfinity;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * (q - v[k]) + f[v[k]];
  }
  f = d;
}

// Squared distance, in cells, from every cell to the nearest blocked cell; outside the grid counts as blocked.
std::vector<double> SquaredClearanceCells(const sim::FloorGrid& grid) {
  const int w = grid.width + 2, h = grid.height + 2;
  std::vector<double> field(static_cast<std::size_t>(w) * h, 0.0);
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (grid.free[static_cast<std::size_t>(y) * grid.width + x]) field[(y + 1) * w + x + 1] = kInfinity;
    }
  }
  std::vector<double> line;
  for (int x = 0; x < w; ++x) {
    line.resize(h);
    for (int y = 0; y < h; ++y) line[y] = field[y * w + x];
    DistanceTransform1d(line);
    for (int y = 0; y < h; ++y) field[y * w + x] = line[y];
  }
  for (int y = 0; y < h; ++y) {
    line.assign(field.begin() + y * w, field.begin() + (y + 1) * w);
    DistanceTransform1d(line);
    std::copy(line.begin(), line.end(), field.begin() + y * w);
  }
  std::vector<double> inner(static_cast<std::size_t>(grid.width) * grid.height);
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x)
      inner[static_cast<std::size_t>(y) * grid.width + x] = field[(y + 1) * w + x + 1];
  }
  return inner;
}

Eigen::Vector2d CellCentre(const sim::FloorGrid& grid, int x, int y) {
  return {grid.origin_x_m + (x + 0.5) * grid.resolution_m, grid.origin_y_m + (y + 0.5) * grid.resolution_m};
}

}  // namespace

std::vector<std::uint8_t> ReachableCells(const sim::World& world, const VisibilitySettings& settings) {
  const sim::FloorGrid& grid = world.floor;
  const std::vector<double> clearance = SquaredClearanceCells(grid);
  // The clearance runs centre to centre; the blocked cell's edge is half a cell nearer.
  const double needed_cells =
      (settings.footprint.width_m / 2 + settings.footprint.clearance_m) / grid.resolution_m + 0.5;
  const auto passable = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < grid.width && y < grid.height &&
           clearance[static_cast<std::size_t>(y) * grid.width + x] >= needed_cells * needed_cells;
  };
  const int start_x = static_cast<int>(std::floor((world.default_start.x - grid.origin_x_m) / grid.resolution_m));
  const int start_y = static_cast<int>(std::floor((world.default_start.y - grid.origin_y_m) / grid.resolution_m));
  if (!passable(start_x, start_y)) {
    throw std::invalid_argument("world '" + world.name + "': the default start is not clear floor for the base");
  }
  std::vector<std::uint8_t> reachable(grid.free.size(), 0);
  std::vector<std::pair<int, int>> stack = {{start_x, start_y}};
  reachable[static_cast<std::size_t>(start_y) * grid.width + start_x] = 1;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (!passable(nx, ny)) continue;
        std::uint8_t& seen = reachable[static_cast<std::size_t>(ny) * grid.width + nx];
        if (seen) continue;
        seen = 1;
        stack.emplace_back(nx, ny);
      }
    }
  }
  return reachable;
}

std::vector<Eigen::Vector3d> ReachableViewpoints(const sim::World& world, const VisibilitySettings& settings) {
  const sim::FloorGrid& grid = world.floor;
  const std::vector<std::uint8_t> reachable = ReachableCells(world, settings);
  const double spacing = settings.viewpoint_spacing_m;
  const int columns = static_cast<int>(std::ceil(grid.width * grid.resolution_m / spacing));
  const int rows = static_cast<int>(std::ceil(grid.height * grid.resolution_m / spacing));
  // Reachable floor cells per viewpoint cell.
  std::vector<std::vector<std::pair<int, int>>> buckets(static_cast<std::size_t>(columns) * rows);
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (!reachable[static_cast<std::size_t>(y) * grid.width + x]) continue;
      const int column = std::min(columns - 1, static_cast<int>((x + 0.5) * grid.resolution_m / spacing));
      const int row = std::min(rows - 1, static_cast<int>((y + 0.5) * grid.resolution_m / spacing));
      buckets[static_cast<std::size_t>(row) * columns + column].emplace_back(x, y);
    }
  }
  std::vector<Eigen::Vector3d> viewpoints;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      auto& cells = buckets[static_cast<std::size_t>(row) * columns + column];
      if (cells.empty()) continue;
      const Eigen::Vector2d centre(grid.origin_x_m + (column + 0.5) * spacing, grid.origin_y_m + (row + 0.5) * spacing);
      std::sort(cells.begin(), cells.end(), [&](const auto& a, const auto& b) {
        return (CellCentre(grid, a.first, a.second) - centre).squaredNorm() <
               (CellCentre(grid, b.first, b.second) - centre).squaredNorm();
      });
      for (const auto& [x, y] : cells) {
        const Eigen::Vector2d position = CellCentre(grid, x, y);
        bool clear = false;
        for (int heading = 0; heading < 4 && !clear; ++heading) {
          clear =
              sim::FootprintFree(world, position.x(), position.y(), heading * std::numbers::pi / 4, settings.footprint);
        }
        if (!clear) continue;
        viewpoints.emplace_back(position.x(), position.y(), settings.floor_z_m + settings.scanner_height_m);
        break;
      }
    }
  }
  return viewpoints;
}

}  // namespace vantage::eval
