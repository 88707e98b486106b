#include "vantage/nbv/path.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace vantage::nbv {

DistanceField Dijkstra(const Grid2D& grid, const Eigen::Vector2i& start, double narrow_cost_factor) {
  DistanceField field;
  field.start = start;
  field.distance_m.assign(grid.cell_count(), DistanceField::kUnreachable);
  field.parent.assign(grid.cell_count(), -1);
  if (!grid.IsTraversable(start)) return field;
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  field.distance_m[grid.Index(start)] = 0.0;
  open.emplace(0.0, grid.Index(start));
  const double diagonal_m = std::sqrt(2.0) * grid.cell_m;
  while (!open.empty()) {
    const auto [distance, index] = open.top();
    open.pop();
    if (distance > field.distance_m[index]) continue;
    const Eigen::Vector2i cell = grid.CellOf(index);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Eigen::Vector2i next = cell + Eigen::Vector2i(dx, dy);
        if (!grid.IsTraversable(next)) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal &&
            (!grid.IsTraversable(cell + Eigen::Vector2i(dx, 0)) || !grid.IsTraversable(cell + Eigen::Vector2i(0, dy))))
          continue;
        const double factor = grid.clear.empty() || grid.IsClear(next) ? 1.0 : narrow_cost_factor;
        const double candidate = distance + factor * (diagonal ? diagonal_m : grid.cell_m);
        const std::size_t next_index = grid.Index(next);
        if (candidate < field.distance_m[next_index]) {
          field.distance_m[next_index] = candidate;
          field.parent[next_index] = static_cast<std::int64_t>(index);
          open.emplace(candidate, next_index);
        }
      }
    }
  }
  return field;
}

std::vector<Eigen::Vector2d> TracePath(const Grid2D& grid, const DistanceField& field, const Eigen::Vector2i& goal) {
  std::vector<Eigen::Vector2d> path;
  if (!grid.Contains(goal) || field.distance_m[grid.Index(goal)] == DistanceField::kUnreachable) return path;
  for (std::int64_t index = static_cast<std::int64_t>(grid.Index(goal)); index >= 0;
       index = field.parent[static_cast<std::size_t>(index)]) {
    path.push_back(grid.CentreOf(grid.CellOf(static_cast<std::size_t>(index))));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

bool SegmentTraversable(const Grid2D& grid, const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  // Every cell the segment touches (2D Amanatides-Woo); where it passes a cell corner, both cells beside it too.
  const Eigen::Vector2d a = (from - grid.min_corner) / grid.cell_m;
  const Eigen::Vector2d b = (to - grid.min_corner) / grid.cell_m;
  Eigen::Vector2i cell = a.array().floor().cast<int>();
  const Eigen::Vector2i last = b.array().floor().cast<int>();
  const Eigen::Vector2d d = b - a;
  int step[2];
  double next_t[2], delta_t[2];
  for (int axis = 0; axis < 2; ++axis) {
    step[axis] = d[axis] > 0 ? 1 : (d[axis] < 0 ? -1 : 0);
    delta_t[axis] = step[axis] != 0 ? 1.0 / std::abs(d[axis]) : std::numeric_limits<double>::infinity();
    next_t[axis] = step[axis] > 0   ? (cell[axis] + 1 - a[axis]) / d[axis]
                   : step[axis] < 0 ? (a[axis] - cell[axis]) / -d[axis]
                                    : std::numeric_limits<double>::infinity();
  }
  if (!grid.IsTraversable(cell)) return false;
  constexpr double kCorner = 1e-6;
  while (cell != last && std::min(next_t[0], next_t[1]) <= 1.0) {
    if (std::abs(next_t[0] - next_t[1]) < kCorner) {
      if (!grid.IsTraversable(cell + Eigen::Vector2i(step[0], 0)) ||
          !grid.IsTraversable(cell + Eigen::Vector2i(0, step[1])))
        return false;
      cell += Eigen::Vector2i(step[0], step[1]);
      next_t[0] += delta_t[0];
      next_t[1] += delta_t[1];
    } else {
      const int axis = next_t[0] < next_t[1] ? 0 : 1;
      cell[axis] += step[axis];
      next_t[axis] += delta_t[axis];
    }
    if (!grid.IsTraversable(cell)) return false;
  }
  return grid.IsTraversable(last);
}

std::vector<Eigen::Vector2d> SimplifyPath(const Grid2D& grid, const std::vector<Eigen::Vector2d>& path) {
  if (path.size() <= 2) return path;
  std::vector<Eigen::Vector2d> corners{path.front()};
  std::size_t anchor = 0;
  while (anchor + 1 < path.size()) {
    // The farthest waypoint still in straight sight of the anchor, on a clear cell when one is in sight.
    std::size_t next = anchor + 1;
    std::size_t narrow = 0;
    for (std::size_t probe = path.size() - 1; probe > anchor + 1; --probe) {
      if (!SegmentTraversable(grid, path[anchor], path[probe])) continue;
      const bool turnable = probe == path.size() - 1 || grid.clear.empty() || grid.IsClear(grid.CellAt(path[probe]));
      if (turnable) {
        next = probe;
        narrow = 0;
        break;
      }
      if (narrow == 0) narrow = probe;
    }
    if (next == anchor + 1 && narrow != 0 && !grid.clear.empty() && !grid.IsClear(grid.CellAt(path[anchor + 1])))
      next = narrow;
    corners.push_back(path[next]);
    anchor = next;
  }
  return corners;
}

double PathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace vantage::nbv
