#include "vantage/thermal_model/plane_support.hpp"

#include <algorithm>
#include <cmath>

#include <absl/container/flat_hash_set.h>

namespace vantage::thermal_model {

std::vector<std::uint64_t> PlaneSupport(VoxelMap& map, const std::vector<std::uint64_t>& inliers, const PlaneFit& fit,
                                        double distance_m, int rings, std::uint64_t inlier_tag) {
  VoxelLookup lookup(map);
  absl::flat_hash_set<std::uint64_t> support;
  std::vector<std::uint64_t> frontier = inliers;
  std::vector<std::uint64_t> next_frontier;
  for (int ring = 0; ring < rings && !frontier.empty(); ++ring) {
    next_frontier.clear();
    for (const std::uint64_t key : frontier) {
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const std::uint64_t next_key = NeighbourKey(key, dx, dy, dz);
            const Voxel* next = lookup.Find(next_key);
            if (next == nullptr || next->inlier_tag == inlier_tag || !next->attributes.kept) continue;
            if (next->attributes.view.dot(fit.normal) <= 0.0) continue;
            if (std::abs(fit.normal.dot(next->attributes.centroid) - fit.offset_m) > distance_m) continue;
            if (!support.insert(next_key).second) continue;
            next_frontier.push_back(next_key);
          }
        }
      }
    }
    std::swap(frontier, next_frontier);
  }
  std::vector<std::uint64_t> keys(inliers);
  keys.insert(keys.end(), support.begin(), support.end());
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace vantage::thermal_model
