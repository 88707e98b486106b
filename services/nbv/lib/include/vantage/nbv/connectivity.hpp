#pragma once

#include <optional>
#include <vector>

#include "vantage/nbv/down_projection.hpp"

namespace vantage::nbv {

// The traversable cell to start from: the robot's own cell, or, when inflation blocks it (the robot stopped close
// to a wall), the nearest traversable cell within `search_radius_m`.
std::optional<Eigen::Vector2i> StartCell(const Grid2D& grid, const Eigen::Vector2d& robot_xy, double search_radius_m);

// BIMBot Algorithm 2's connectivity map: the cells reachable from `start` over traversable cells (8-connected,
// breadth first). Each is a candidate scan position. Returns their indices in the grid.
std::vector<std::size_t> ReachableCells(const Grid2D& grid, const Eigen::Vector2i& start);

}  // namespace vantage::nbv
