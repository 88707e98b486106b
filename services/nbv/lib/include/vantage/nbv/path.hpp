#pragma once

#include <limits>
#include <vector>

#include "vantage/nbv/down_projection.hpp"

namespace vantage::nbv {

// Path lengths (m) from one cell to every traversable cell, and the predecessor on a shortest path.
struct DistanceField {
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();
  Eigen::Vector2i start = Eigen::Vector2i::Zero();
  std::vector<double> distance_m;    // per grid cell; kUnreachable off the connected traversable region
  std::vector<std::int64_t> parent;  // -1 at the start and off the region
};

// Dijkstra over traversable cells, 8-connected (diagonal steps cost sqrt 2 cells). A diagonal step is only taken
// when both side cells are traversable too, so the path never cuts an obstacle's corner. A step into a cell that is
// not clear costs `narrow_cost_factor` times its length, so paths keep to open floor and use doors where needed.
DistanceField Dijkstra(const Grid2D& grid, const Eigen::Vector2i& start, double narrow_cost_factor = 1.0);

// The cell-centre path from the field's start to `goal` (empty when unreachable), start first.
std::vector<Eigen::Vector2d> TracePath(const Grid2D& grid, const DistanceField& field, const Eigen::Vector2i& goal);

// Whether the straight segment between two points stays on traversable cells (sampled finer than a cell).
bool SegmentTraversable(const Grid2D& grid, const Eigen::Vector2d& from, const Eigen::Vector2d& to);

// Keeps only the corners of a path: drops every waypoint the previous kept one can see over traversable cells.
// The robot turns on the spot at a corner, so corners are put on clear cells wherever the path allows.
std::vector<Eigen::Vector2d> SimplifyPath(const Grid2D& grid, const std::vector<Eigen::Vector2d>& path);

double PathLength(const std::vector<Eigen::Vector2d>& path);

}  // namespace vantage::nbv
