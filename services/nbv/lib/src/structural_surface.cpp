#include "vantage/nbv/structural_surface.hpp"

#include <algorithm>
#include <bit>

namespace vantage::nbv {
namespace {

constexpr int kUp = 4;    // +z face
constexpr int kDown = 5;  // -z face

bool IsFree(const VoxelGrid& grid, Eigen::Vector3i voxel, int side) {
  voxel[side / 2] += side % 2 == 0 ? 1 : -1;
  return grid.Contains(voxel) && grid.At(voxel) == VoxelState::kFree;
}

int ModeOf(const std::vector<int>& counts) {
  return counts.empty() ? -1 : static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
}

}  // namespace

StructuralSurface ClassifyStructuralSurface(const VoxelGrid& grid, double wall_min_occupied_share,
                                            double scanner_height_m) {
  StructuralSurface surface;
  surface.faces.assign(grid.states.size(), 0);
  const int layers = grid.size.z();
  if (layers == 0) return surface;
  // The floor and ceiling layers by vote of the columns: clutter moves a column's lowest or highest occupied voxel,
  // not the building's.
  const int scanner_layer = grid.VoxelAt({0.0, 0.0, scanner_height_m}).z();
  std::vector<int> lowest(static_cast<std::size_t>(layers), 0), highest(static_cast<std::size_t>(layers), 0);
  for (int y = 0; y < grid.size.y(); ++y) {
    for (int x = 0; x < grid.size.x(); ++x) {
      int low = -1, high = -1;
      for (int z = 0; z < layers; ++z) {
        if (grid.At({x, y, z}) != VoxelState::kOccupied) continue;
        if (low < 0) low = z;
        high = z;
      }
      if (low >= 0 && low < scanner_layer) ++lowest[static_cast<std::size_t>(low)];
      if (high > scanner_layer) ++highest[static_cast<std::size_t>(high)];
    }
  }
  surface.floor_layer = ModeOf(lowest);
  surface.ceiling_layer = ModeOf(highest);
  if (lowest[static_cast<std::size_t>(surface.floor_layer)] == 0) surface.floor_layer = -1;
  if (highest[static_cast<std::size_t>(surface.ceiling_layer)] == 0) surface.ceiling_layer = -1;
  if (surface.floor_layer < 0 || surface.ceiling_layer < 0) return surface;

  // Wall columns are judged between the floor's two possible layers and the ceiling's.
  const int middle_first = surface.floor_layer + 2, middle_last = surface.ceiling_layer - 1;
  for (int y = 0; y < grid.size.y(); ++y) {
    for (int x = 0; x < grid.size.x(); ++x) {
      int occupied = 0, known = 0;
      for (int z = middle_first; z <= middle_last; ++z) {
        const VoxelState state = grid.At({x, y, z});
        occupied += state == VoxelState::kOccupied ? 1 : 0;
        known += state != VoxelState::kUnknown ? 1 : 0;
      }
      const bool wall = known > 0 && occupied >= wall_min_occupied_share * known;
      for (int z = 0; z < layers; ++z) {
        const Eigen::Vector3i voxel(x, y, z);
        const std::size_t index = grid.Index(voxel);
        if (grid.states[index] == VoxelState::kUnknown && z >= surface.floor_layer && z <= surface.ceiling_layer) {
          // The edge of the explored space: surface may lie there (a room seen only through its door).
          unsigned faces = 0;
          for (int side = 0; side < 6; ++side)
            if (IsFree(grid, voxel, side)) faces |= 1u << side;
          surface.faces[index] = static_cast<std::uint8_t>(faces);
          surface.frontier_face_count += static_cast<std::size_t>(std::popcount(faces));
          continue;
        }
        if (grid.states[index] != VoxelState::kOccupied) continue;
        unsigned faces = 0;
        if ((z == surface.floor_layer || z == surface.floor_layer + 1) && IsFree(grid, voxel, kUp)) faces |= 1u << kUp;
        if ((z == surface.ceiling_layer || z == surface.ceiling_layer - 1) && IsFree(grid, voxel, kDown))
          faces |= 1u << kDown;
        if (wall && z > surface.floor_layer && z < surface.ceiling_layer)
          for (int side = 0; side < 4; ++side)
            if (IsFree(grid, voxel, side)) faces |= 1u << side;
        surface.faces[index] = static_cast<std::uint8_t>(faces);
        surface.face_count += static_cast<std::size_t>(std::popcount(faces));
      }
    }
  }
  return surface;
}

}  // namespace vantage::nbv
