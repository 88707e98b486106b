#include "vantage/nbv/connectivity.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace vantage::nbv {

std::optional<Eigen::Vector2i> StartCell(const Grid2D& grid, const Eigen::Vector2d& robot_xy, double search_radius_m) {
  const Eigen::Vector2i robot = grid.CellAt(robot_xy);
  if (grid.IsTraversable(robot)) return robot;
  const int reach = static_cast<int>(std::ceil(search_radius_m / grid.cell_m));
  std::optional<Eigen::Vector2i> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const Eigen::Vector2i cell = robot + Eigen::Vector2i(dx, dy);
      const double distance = std::hypot(dx, dy) * grid.cell_m;
      if (distance <= search_radius_m && distance < best_distance && grid.IsTraversable(cell)) {
        best = cell;
        best_distance = distance;
      }
    }
  }
  return best;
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
