#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/occupancy_map.hpp"
#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

enum class CellState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

// The down-projected 2D map of the slice between floor and ceiling (BIMBot Algorithm 2, line 5), with MoPATD's
// safety inflation: `traversable` marks the cells a robot centre may pass, driving along its length (its half width
// plus margin from every obstacle); `clear` the cells where it may also turn on the spot and stand to scan (its
// circumscribed radius plus margin). A 0.9 m door is traversable but nowhere clear.
struct Grid2D {
  Eigen::Vector2d min_corner = Eigen::Vector2d::Zero();
  double cell_m = 0.1;
  Eigen::Vector2i size = Eigen::Vector2i::Zero();
  std::vector<CellState> states;  // x fastest
  std::vector<std::uint8_t> traversable;
  std::vector<std::uint8_t> clear;

  std::size_t cell_count() const { return static_cast<std::size_t>(size.x()) * static_cast<std::size_t>(size.y()); }
  bool Contains(const Eigen::Vector2i& cell) const {
    return (cell.array() >= 0).all() && (cell.array() < size.array()).all();
  }
  std::size_t Index(const Eigen::Vector2i& cell) const {
    return static_cast<std::size_t>(cell.x()) + static_cast<std::size_t>(size.x()) * static_cast<std::size_t>(cell.y());
  }
  Eigen::Vector2i CellOf(std::size_t index) const {
    return {static_cast<int>(index % static_cast<std::size_t>(size.x())),
            static_cast<int>(index / static_cast<std::size_t>(size.x()))};
  }
  Eigen::Vector2i CellAt(const Eigen::Vector2d& point) const {
    return ((point - min_corner) / cell_m).array().floor().cast<int>();
  }
  Eigen::Vector2d CentreOf(const Eigen::Vector2i& cell) const {
    return min_corner + (cell.cast<double>().array() + 0.5).matrix() * cell_m;
  }
  bool IsTraversable(const Eigen::Vector2i& cell) const { return Contains(cell) && traversable[Index(cell)] != 0; }
  bool IsClear(const Eigen::Vector2i& cell) const { return Contains(cell) && clear[Index(cell)] != 0; }
};

struct DownProjectionSettings {
  double band_min_z_m = 0.1;         // obstacle slice: a little above the floor ...
  double band_max_z_m = 1.5;         // ... to robot height
  double inflation_radius_m = 0.37;  // robot's circumscribed radius + safety margin: where it may turn
  double passage_radius_m = 0.23;    // robot's half width + safety margin: where it may drive straight
};

// Builds the 2D grid over the voxel grid's xy extent at the obstacle cell size of the map:
// occupied where a measured point lies in the height band (the 2D projection of occupied voxels, at a finer cell
// than the 0.4 m octree so doors stay open); free where every voxel of the octree column in the band is known (free,
// or occupied with no point in this cell) or lies under the blind cone of a scan (below its lowest ray, where the base
// stood); else unknown. Obstacles and unknown cells are then inflated by
// `passage_radius_m` (traversable) and `inflation_radius_m` (clear), each + a cell diagonal, for where in their cells
// the obstacle and the robot's centre lie: the footprint covers only cells known free.
Grid2D DownProject(const VoxelGrid& voxels, const std::unordered_set<Eigen::Vector2i, Hash2i>& obstacle_cells,
                   double obstacle_cell_m, const DownProjectionSettings& settings);

}  // namespace vantage::nbv
