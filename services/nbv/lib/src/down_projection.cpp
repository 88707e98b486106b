#include "vantage/nbv/down_projection.hpp"

#include <cmath>

namespace vantage::nbv {
namespace {

// Which voxel layers of the grid have their centre inside the height band.
std::pair<int, int> BandLayers(const VoxelGrid& voxels, const DownProjectionSettings& settings) {
  const double resolution = voxels.resolution_m;
  const int first = static_cast<int>(std::ceil((settings.band_min_z_m - voxels.min_corner.z()) / resolution - 0.5));
  const int last = static_cast<int>(std::floor((settings.band_max_z_m - voxels.min_corner.z()) / resolution - 0.5));
  return {std::max(first, 0), std::min(last, voxels.size.z() - 1)};
}

// Whether a scan's lowest ray passes above `top_z` at `xy`: the scanner could not see below it there. That cone
// under the scanner is where the base stood and the way it came, so it is taken as free space (as a robot's costmap
// clears its own footprint); farther out, an unknown layer is unknown.
bool UnderBlindCone(const std::vector<ScanViewpoint>& viewpoints, const Eigen::Vector2d& xy, double top_z) {
  for (const ScanViewpoint& viewpoint : viewpoints) {
    if (viewpoint.min_elevation_deg >= 0.0 || viewpoint.min_elevation_deg <= -90.0) continue;
    const double distance_m = (xy - viewpoint.origin.head<2>()).norm();
    const double lowest_ray_z =
        viewpoint.origin.z() + distance_m * std::tan(viewpoint.min_elevation_deg * M_PI / 180.0);
    if (lowest_ray_z >= top_z) return true;
  }
  return false;
}

// Whether every voxel of the column's band is known. Free space seen at one height says nothing about another: a
// chair seat, a shelf board or a table top the scans have not seen yet may sit in an unknown layer above free floor.
// An occupied layer counts as known: the measured points in it (the obstacle cells) say where in the voxel the
// obstacle lies, so the rest of a wall's voxel stays open for a door.
bool BandKnown(const VoxelGrid& voxels, const std::vector<ScanViewpoint>& viewpoints, const Eigen::Vector2d& xy,
               int layer_first, int layer_last) {
  if (layer_first > layer_last) return false;
  const Eigen::Vector3i column = voxels.VoxelAt({xy.x(), xy.y(), voxels.min_corner.z()});
  for (int layer = layer_first; layer <= layer_last; ++layer) {
    const Eigen::Vector3i voxel(column.x(), column.y(), layer);
    if (!voxels.Contains(voxel)) return false;
    if (voxels.At(voxel) != VoxelState::kUnknown) continue;
    const double top_z = voxels.min_corner.z() + (layer + 1) * voxels.resolution_m;
    if (!UnderBlindCone(viewpoints, xy, top_z)) return false;
  }
  return true;
}

// The cells the footprint must keep its distance from: obstacles, and unknown cells that border free ones (the
// robot may not reach into space nobody has seen; unknown cells away from free space are never near a robot centre).
std::vector<Eigen::Vector2i> InflationSources(const Grid2D& grid) {
  std::vector<Eigen::Vector2i> sources;
  for (std::size_t i = 0; i < grid.cell_count(); ++i) {
    if (grid.states[i] == CellState::kFree) continue;
    const Eigen::Vector2i cell = grid.CellOf(i);
    bool borders_free = grid.states[i] == CellState::kOccupied;
    for (int dy = -1; dy <= 1 && !borders_free; ++dy)
      for (int dx = -1; dx <= 1 && !borders_free; ++dx) {
        const Eigen::Vector2i next = cell + Eigen::Vector2i(dx, dy);
        borders_free = grid.Contains(next) && grid.states[grid.Index(next)] == CellState::kFree;
      }
    if (borders_free) sources.push_back(cell);
  }
  return sources;
}

}  // namespace

Grid2D DownProject(const VoxelGrid& voxels, const std::unordered_set<Eigen::Vector2i, Hash2i>& obstacle_cells,
                   double obstacle_cell_m, const DownProjectionSettings& settings) {
  Grid2D grid;
  grid.cell_m = obstacle_cell_m;
  if (voxels.states.empty()) return grid;
  // Cells aligned with the obstacle cells (cell = floor(xy / edge)), covering the voxel grid.
  const Eigen::Vector2i first = (voxels.min_corner.head<2>() / obstacle_cell_m).array().floor().cast<int>();
  const Eigen::Vector2i last =
      (voxels.MaxCorner().head<2>() / obstacle_cell_m).array().ceil().cast<int>() - Eigen::Array2i::Ones();
  grid.min_corner = first.cast<double>() * obstacle_cell_m;
  grid.size = last - first + Eigen::Vector2i::Ones();
  grid.states.assign(grid.cell_count(), CellState::kUnknown);
  grid.traversable.assign(grid.cell_count(), 0);

  // Free space from the finest octree the map keeps (see VoxelGrid::fine_band).
  const VoxelGrid& band = voxels.fine_band ? *voxels.fine_band : voxels;
  const auto [layer_first, layer_last] = BandLayers(band, settings);
  for (int y = 0; y < grid.size.y(); ++y) {
    for (int x = 0; x < grid.size.x(); ++x) {
      if (BandKnown(band, voxels.viewpoints, grid.CentreOf({x, y}), layer_first, layer_last)) {
        grid.states[grid.Index({x, y})] = CellState::kFree;
      }
    }
  }
  for (const Eigen::Vector2i& cell : obstacle_cells) {
    const Eigen::Vector2i local = cell - first;
    if (grid.Contains(local)) grid.states[grid.Index(local)] = CellState::kOccupied;
  }
  const std::vector<Eigen::Vector2i> obstacles = InflationSources(grid);

  // Inflate: a robot centre may not lie within the radius of an obstacle or unknown cell. Cells are compared centre
  // to centre, but the obstacle lies anywhere in its cell and a straight leg crosses the robot's cells anywhere, each
  // up to half a cell diagonal off the centre: one cell diagonal more keeps the radius wherever the two are (with half
  // a cell, a leg along the basement's S1/S2 door leaf came to 0.14 m of it, where the half width and clearance need
  // 0.21 m).
  const auto inflate = [&](double radius_m, std::vector<std::uint8_t>& allowed) {
    for (std::size_t i = 0; i < grid.cell_count(); ++i) allowed[i] = grid.states[i] == CellState::kFree;
    const double reach = radius_m + std::sqrt(2.0) * obstacle_cell_m;
    const int reach_cells = static_cast<int>(std::ceil(reach / obstacle_cell_m));
    std::vector<Eigen::Vector2i> disc;
    for (int dy = -reach_cells; dy <= reach_cells; ++dy)
      for (int dx = -reach_cells; dx <= reach_cells; ++dx)
        if (std::hypot(dx, dy) * obstacle_cell_m <= reach) disc.emplace_back(dx, dy);
    for (const Eigen::Vector2i& obstacle : obstacles) {
      for (const Eigen::Vector2i& offset : disc) {
        const Eigen::Vector2i cell = obstacle + offset;
        if (grid.Contains(cell)) allowed[grid.Index(cell)] = 0;
      }
    }
  };
  grid.clear.assign(grid.cell_count(), 0);
  inflate(std::min(settings.passage_radius_m, settings.inflation_radius_m), grid.traversable);
  inflate(settings.inflation_radius_m, grid.clear);
  return grid;
}

}  // namespace vantage::nbv
