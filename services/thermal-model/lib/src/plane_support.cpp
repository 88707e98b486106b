#include "vantage/thermal_model/plane_support.hpp"

#include <algorithm>
#include <cmath>

#include <absl/container/flat_hash_set.h>

namespace vantage::thermal_model {

std::vector<std::uint64_t> PlaneSupport(VoxelMap& map, const std::vector<std::uint64_t>& inliers, const PlaneFit& fit,
                                        double distance_m, int rings) {
  VoxelLookup lookup(map);
  absl::flat_hash_set<std::uint64_t> support(inliers.begin(), inliers.end());
  std::vector<std::uint64_t> frontier = inliers;
  std::vector<std::uint64_t> next_frontier;
  for (int ring = 0; ring < rings && !frontier.empty(); ++ring) {
    next_frontier.clear();
    for (const std::uint64_t key : frontier) {
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const std::uint64_t next_key = NeighbourKey(key, dx, dy, dz);
            if (support.contains(next_key)) continue;
            const Voxel* next = lookup.Find(next_key);
            if (next == nullptr || !next->attributes.kept) continue;
            if (next->attributes.view.dot(fit.normal) <= 0.0) continue;
            if (std::abs(fit.normal.dot(next->attributes.centroid) - fit.offset_m) > distance_m) continue;
            support.insert(next_key);
            next_frontier.push_back(next_key);
          }
        }
      }
    }
    std::swap(frontier, next_frontier);
  }
  std::vector<std::uint64_t> keys(support.begin(), support.end());
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace vantage::thermal_model
