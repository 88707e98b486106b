#include "vantage/nbv/gain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "vantage/geometry/angles.hpp"
#include "vantage/nbv/voxel_traversal.hpp"

namespace vantage::nbv {

std::uint32_t NextStamp(const VoxelGrid& grid, GainScratch& scratch) {
  if (scratch.stamps.size() != grid.states.size()) {
    scratch.stamps.assign(grid.states.size(), 0);
    scratch.current = 0;
  }
  if (++scratch.current == 0) {  // wrapped: old stamps could alias
    std::fill(scratch.stamps.begin(), scratch.stamps.end(), 0);
    scratch.current = 1;
  }
  return scratch.current;
}

std::vector<Eigen::Vector3f> RayDirections(const GainSettings& settings, double resolution_m) {
  const double step_rad =
      settings.ray_step_deg > 0.0 ? Radians(settings.ray_step_deg) : resolution_m / settings.ray_spacing_range_m;
  const double low = Radians(settings.fov_min_deg);
  const double high = Radians(settings.fov_max_deg);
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
  if (!grid.Contains(grid.VoxelAt(origin))) return view;
  const std::uint32_t stamp = NextStamp(grid, scratch);
  for (const Eigen::Vector3f& direction : directions) {
    bool ended = false;  // the ray has met its first non-free voxel within range
    TraverseRay(grid, origin, direction, settings.max_range_m, [&](std::size_t index, double range_m) {
      const VoxelState state = grid.states[index];
      if (state == VoxelState::kOccupied) {
        if (!ended && range_m >= settings.min_range_m) ++view.rays_on_map;
        return false;
      }
      if (state == VoxelState::kUnknown && range_m >= settings.min_range_m) {
        if (!ended) ++view.rays_into_unknown;
        ended = true;
        if (scratch.stamps[index] != stamp) {
          scratch.stamps[index] = stamp;
          ++view.gain;
        }
      }
      return true;
    });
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
