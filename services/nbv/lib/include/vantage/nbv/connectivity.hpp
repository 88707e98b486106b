#pragma once

#include <optional>
#include <vector>

#include "vantage/nbv/down_projection.hpp"

namespace vantage::nbv {

// The cell a path starts from: the robot's own cell when the base can turn there; else (drift left it where its
// footprint cannot turn, or inflation blocks its cell) the nearest cell within `search_radius_m` where it can, and
// which it reaches driving straight; else its own cell if traversable, else the nearest traversable cell.
std::optional<Eigen::Vector2i> StartCell(const Grid2D& grid, const Eigen::Vector2d& robot_xy, double search_radius_m);

// BIMBot Algorithm 2's connectivity map: the cells reachable from `start` over traversable cells (8-connected,
// breadth first). Each is a candidate scan position. Returns their indices in the grid.
std::vector<std::size_t> ReachableCells(const Grid2D& grid, const Eigen::Vector2i& start);

}  // namespace vantage::nbv
