#include "vantage/nbv/connectivity.hpp"

#include <cmath>
#include <limits>
#include <queue>

#include "vantage/nbv/path.hpp"

namespace vantage::nbv {

std::optional<Eigen::Vector2i> StartCell(const Grid2D& grid, const Eigen::Vector2d& robot_xy, double search_radius_m) {
  const Eigen::Vector2i robot = grid.CellAt(robot_xy);
  const bool has_clear = !grid.clear.empty();
  if (grid.IsTraversable(robot) && (!has_clear || grid.IsClear(robot))) return robot;
  // The nearest cell where the base can turn, that it reaches driving straight (forwards or backwards); else, as a
  // last resort, the nearest traversable cell.
  const int reach = static_cast<int>(std::ceil(search_radius_m / grid.cell_m));
  std::optional<Eigen::Vector2i> best_clear, best_traversable;
  double clear_distance = std::numeric_limits<double>::infinity();
  double traversable_distance = std::numeric_limits<double>::infinity();
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const Eigen::Vector2i cell = robot + Eigen::Vector2i(dx, dy);
      const double distance = std::hypot(dx, dy) * grid.cell_m;
      if (distance > search_radius_m || !grid.IsTraversable(cell)) continue;
      if (distance < traversable_distance) {
        best_traversable = cell;
        traversable_distance = distance;
      }
      if (has_clear && distance < clear_distance && grid.IsClear(cell) &&
          (!grid.IsTraversable(robot) || SegmentTraversable(grid, grid.CentreOf(robot), grid.CentreOf(cell)))) {
        best_clear = cell;
        clear_distance = distance;
      }
    }
  }
  if (best_clear) return best_clear;
  if (grid.IsTraversable(robot)) return robot;
  return best_traversable;
}

std::vector<std::size_t> ReachableCells(const Grid2D& grid, const Eigen::Vector2i& start) {
  std::vector<std::size_t> reached;
  if (!grid.IsTraversable(start)) return reached;
  std::vector<std::uint8_t> seen(grid.cell_count(), 0);
  std::queue<Eigen::Vector2i> frontier;
  frontier.push(start);
  seen[grid.Index(start)] = 1;
  while (!frontier.empty()) {
    const Eigen::Vector2i cell = frontier.front();
    frontier.pop();
    reached.push_back(grid.Index(cell));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector2i next = cell + Eigen::Vector2i(dx, dy);
        if (!grid.IsTraversable(next) || seen[grid.Index(next)]) continue;
        seen[grid.Index(next)] = 1;
        frontier.push(next);
      }
    }
  }
  return reached;
}

}  // namespace vantage::nbv
