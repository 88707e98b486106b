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

  const auto [layer_first, layer_last] = BandLayers(voxels, settings);
  for (int y = 0; y < grid.size.y(); ++y) {
    for (int x = 0; x < grid.size.x(); ++x) {
      const Eigen::Vector2d centre = grid.CentreOf({x, y});
      const Eigen::Vector3i column = voxels.VoxelAt({centre.x(), centre.y(), voxels.min_corner.z()});
      for (int layer = layer_first; layer <= layer_last; ++layer) {
        const Eigen::Vector3i voxel(column.x(), column.y(), layer);
        if (voxels.Contains(voxel) && voxels.At(voxel) == VoxelState::kFree) {
          grid.states[grid.Index({x, y})] = CellState::kFree;
          break;
        }
      }
    }
  }
  std::vector<Eigen::Vector2i> obstacles;
  for (const Eigen::Vector2i& cell : obstacle_cells) {
    const Eigen::Vector2i local = cell - first;
    if (!grid.Contains(local)) continue;
    grid.states[grid.Index(local)] = CellState::kOccupied;
    obstacles.push_back(local);
  }

  // Inflate: a robot centre may not lie within the radius of an obstacle cell.
  const auto inflate = [&](double radius_m, std::vector<std::uint8_t>& allowed) {
    for (std::size_t i = 0; i < grid.cell_count(); ++i) allowed[i] = grid.states[i] == CellState::kFree;
    const double reach = radius_m + 0.5 * obstacle_cell_m;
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
