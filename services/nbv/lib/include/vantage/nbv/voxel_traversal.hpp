#pragma once

#include <limits>

#include <Eigen/Core>

#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

// Amanatides-Woo traversal of the voxels a ray from `origin` (mission frame, inside the grid) crosses, nearest first,
// up to `max_range_m` or the grid's edge. `visit(index, entry_range_m)` is called for every voxel, the start voxel
// included, with the grid index and the range at which the ray enters it; returning false ends the ray.
template <typename Visit>
void TraverseRay(const VoxelGrid& grid, const Eigen::Vector3d& origin, const Eigen::Vector3f& direction,
                 double max_range_m, Visit&& visit) {
  const Eigen::Vector3i start = grid.VoxelAt(origin);
  if (!grid.Contains(start)) return;
  const Eigen::Vector3f local = ((origin - grid.min_corner) / grid.resolution_m).cast<float>();  // in voxels
  const float max_range = static_cast<float>(max_range_m / grid.resolution_m);
  const float to_metres = static_cast<float>(grid.resolution_m);
  const float infinity = std::numeric_limits<float>::infinity();
  const long stride[3] = {1, grid.size.x(), static_cast<long>(grid.size.x()) * grid.size.y()};
  int voxel[3] = {start.x(), start.y(), start.z()};
  int step[3];
  float next_t[3];
  float delta_t[3];
  for (int axis = 0; axis < 3; ++axis) {
    const float d = direction[axis];
    if (d > 0.0f) {
      step[axis] = 1;
      delta_t[axis] = 1.0f / d;
      next_t[axis] = (static_cast<float>(voxel[axis] + 1) - local[axis]) / d;
    } else if (d < 0.0f) {
      step[axis] = -1;
      delta_t[axis] = -1.0f / d;
      next_t[axis] = (local[axis] - static_cast<float>(voxel[axis])) / -d;
    } else {
      step[axis] = 0;
      delta_t[axis] = infinity;
      next_t[axis] = infinity;
    }
  }
  long index = voxel[0] + stride[1] * voxel[1] + stride[2] * voxel[2];
  float entry_t = 0.0f;
  while (entry_t <= max_range) {
    if (!visit(static_cast<std::size_t>(index), entry_t * to_metres)) return;
    const int axis = next_t[0] < next_t[1] ? (next_t[0] < next_t[2] ? 0 : 2) : (next_t[1] < next_t[2] ? 1 : 2);
    entry_t = next_t[axis];
    next_t[axis] += delta_t[axis];
    voxel[axis] += step[axis];
    if (voxel[axis] < 0 || voxel[axis] >= grid.size[axis]) return;  // left the region of interest for good
    index += step[axis] * stride[axis];
  }
}

}  // namespace vantage::nbv
