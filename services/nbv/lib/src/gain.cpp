#include "vantage/nbv/gain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace vantage::nbv {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace

std::vector<Eigen::Vector3f> RayDirections(const GainSettings& settings, double resolution_m) {
  const double step_rad = settings.ray_step_deg > 0.0 ? settings.ray_step_deg * kDegToRad : resolution_m / 8.0;
  const double low = settings.fov_min_deg * kDegToRad;
  const double high = settings.fov_max_deg * kDegToRad;
  std::vector<Eigen::Vector3f> directions;
  const int rings = std::max(1, static_cast<int>(std::ceil((high - low) / step_rad)));
  for (int ring = 0; ring <= rings; ++ring) {
    const double elevation = low + (high - low) * ring / rings;
    const double circumference = 2.0 * std::numbers::pi * std::cos(elevation);
    const int count = std::max(1, static_cast<int>(std::ceil(circumference / step_rad)));
    for (int i = 0; i < count; ++i) {
      const double azimuth = 2.0 * std::numbers::pi * i / count;
      directions.emplace_back(static_cast<float>(std::cos(elevation) * std::cos(azimuth)),
                              static_cast<float>(std::cos(elevation) * std::sin(azimuth)),
                              static_cast<float>(std::sin(elevation)));
    }
  }
  return directions;
}

ViewEstimate EstimateView(const VoxelGrid& grid, const Eigen::Vector3d& origin,
                          const std::vector<Eigen::Vector3f>& directions, const GainSettings& settings,
                          GainScratch& scratch) {
  ViewEstimate view;
  const Eigen::Vector3i start = grid.VoxelAt(origin);
  if (!grid.Contains(start)) return view;
  if (scratch.stamps.size() != grid.states.size()) {
    scratch.stamps.assign(grid.states.size(), 0);
    scratch.current = 0;
  }
  if (++scratch.current == 0) {  // wrapped: old stamps could alias
    std::fill(scratch.stamps.begin(), scratch.stamps.end(), 0);
    scratch.current = 1;
  }
  const std::uint32_t stamp = scratch.current;
  const Eigen::Vector3f local = ((origin - grid.min_corner) / grid.resolution_m).cast<float>();  // in voxels
  const float max_range = static_cast<float>(settings.max_range_m / grid.resolution_m);
  const float min_range = static_cast<float>(settings.min_range_m / grid.resolution_m);
  const float infinity = std::numeric_limits<float>::infinity();
  const int stride_y = grid.size.x();
  const int stride_z = grid.size.x() * grid.size.y();

  for (const Eigen::Vector3f& direction : directions) {
    // Amanatides-Woo voxel traversal in voxel units.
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
    float entry_t = 0.0f;
    bool ended = false;  // the ray has met its first non-free voxel within range
    while (entry_t <= max_range) {
      const std::size_t index = static_cast<std::size_t>(voxel[0] + stride_y * voxel[1] + stride_z * voxel[2]);
      const VoxelState state = grid.states[index];
      if (state == VoxelState::kOccupied) {
        if (!ended && entry_t >= min_range) ++view.rays_on_map;
        break;
      }
      if (state == VoxelState::kUnknown && entry_t >= min_range) {
        if (!ended) ++view.rays_into_unknown;
        ended = true;
        if (scratch.stamps[index] != stamp) {
          scratch.stamps[index] = stamp;
          ++view.gain;
        }
      }
      const int axis = next_t[0] < next_t[1] ? (next_t[0] < next_t[2] ? 0 : 2) : (next_t[1] < next_t[2] ? 1 : 2);
      entry_t = next_t[axis];
      next_t[axis] += delta_t[axis];
      voxel[axis] += step[axis];
      if (voxel[axis] < 0 || voxel[axis] >= grid.size[axis]) break;  // left the region of interest for good
    }
  }
  return view;
}

std::vector<ViewEstimate> EstimateViews(const VoxelGrid& grid, const std::vector<Eigen::Vector3d>& origins,
                                        const GainSettings& settings) {
  const std::vector<Eigen::Vector3f> directions = RayDirections(settings, grid.resolution_m);
  GainScratch scratch;
  std::vector<ViewEstimate> views(origins.size());
  for (std::size_t i = 0; i < origins.size(); ++i) {
    views[i] = EstimateView(grid, origins[i], directions, settings, scratch);
  }
  return views;
}

std::vector<ViewEstimate> EstimateViewsParallel(const VoxelGrid& grid, const std::vector<Eigen::Vector3d>& origins,
                                                const GainSettings& settings) {
  const std::vector<Eigen::Vector3f> directions = RayDirections(settings, grid.resolution_m);
  tbb::enumerable_thread_specific<GainScratch> scratches;
  std::vector<ViewEstimate> views(origins.size());
  tbb::parallel_for(std::size_t{0}, origins.size(), [&](std::size_t i) {
    views[i] = EstimateView(grid, origins[i], directions, settings, scratches.local());
  });
  return views;
}

}  // namespace vantage::nbv
