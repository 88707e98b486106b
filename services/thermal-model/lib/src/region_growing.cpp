#include "vantage/thermal_model/region_growing.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "vantage/geometry/angles.hpp"

namespace vantage::thermal_model {

bool IsSeedVoxel(const Voxel& voxel, double max_curvature) {
  return voxel.attributes.kept && voxel.attributes.has_normal && voxel.attributes.curvature < max_curvature;
}

std::vector<std::vector<std::uint64_t>> GrowRegions(VoxelMap& map, const std::vector<std::uint64_t>& starts,
                                                    const RegionGrowingSettings& settings, std::uint32_t pass) {
  VoxelLookup lookup(map);
  const double min_cos = std::cos(Radians(settings.smoothness_angle_deg));
  const double max_step_m = 0.4 * map.voxel_m();
  std::vector<std::tuple<double, std::uint64_t>> seeds;
  seeds.reserve(starts.size());
  for (const std::uint64_t key : starts) {
    const Voxel* voxel = lookup.Find(key);
    if (voxel != nullptr && IsSeedVoxel(*voxel, settings.max_curvature)) {
      seeds.emplace_back(voxel->attributes.curvature, key);
    }
  }
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());

  std::vector<std::vector<std::uint64_t>> regions;
  std::vector<std::uint64_t> frontier;
  for (const auto& [curvature, seed] : seeds) {
    Voxel* seed_voxel = lookup.Find(seed);
    if (seed_voxel->grown == pass) continue;
    std::vector<std::uint64_t> region{seed};
    seed_voxel->grown = pass;
    frontier.assign(1, seed);
    while (!frontier.empty()) {
      const std::uint64_t key = frontier.back();
      frontier.pop_back();
      const Voxel& current = *lookup.Find(key);
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            if (dx == 0 && dy == 0 && dz == 0) continue;
            const std::uint64_t next_key = NeighbourKey(key, dx, dy, dz);
            Voxel* next = lookup.Find(next_key);
            if (next == nullptr || next->grown == pass || !IsSeedVoxel(*next, settings.max_curvature)) continue;
            if (next->attributes.normal.dot(current.attributes.normal) < min_cos) continue;
            // Parallel but offset (a 10 cm step in a wall, two faces of a thin slab): not the same surface.
            const Eigen::Vector3d step = next->attributes.centroid - current.attributes.centroid;
            if (std::abs(current.attributes.normal.dot(step)) > max_step_m ||
                std::abs(next->attributes.normal.dot(step)) > max_step_m) {
              continue;
            }
            next->grown = pass;
            region.push_back(next_key);
            frontier.push_back(next_key);
          }
        }
      }
    }
    std::sort(region.begin(), region.end());
    regions.push_back(std::move(region));
  }
  // Drop the small ones (their voxels stay marked, so a later start inside them does not grow them again).
  std::vector<std::vector<std::uint64_t>> kept;
  for (auto& region : regions) {
    if (static_cast<int>(region.size()) >= settings.min_region_voxels) kept.push_back(std::move(region));
  }
  return kept;
}

}  // namespace vantage::thermal_model
