#pragma once

#include <vector>

#include <Eigen/Core>

#include "eval/visibility_settings.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::eval {

// Free floor cells the base can reach from the world's default start: cells whose distance to the nearest blocked cell
// is at least the footprint's half width plus clearance (so the base fits through, turned along the way), connected
// (8-neighbours) to the start. Row-major over the world's FloorGrid, 1 = reachable. Throws std::invalid_argument when
// the start itself is not such a cell.
std::vector<std::uint8_t> ReachableCells(const sim::World& world, const VisibilitySettings& settings);

// Scanner positions (world frame) for the visible surface: in every viewpoint_spacing_m cell of the floor grid the
// reachable position nearest the cell's centre where the whole footprint stands clear (at one of four headings).
std::vector<Eigen::Vector3d> ReachableViewpoints(const sim::World& world, const VisibilitySettings& settings);

}  // namespace vantage::eval
