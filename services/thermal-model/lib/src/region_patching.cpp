#include "region_patching.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "vantage/geometry/angles.hpp"

namespace vantage::thermal_model {
namespace {

struct Piece {
  std::vector<std::uint64_t> voxels;    // the ones in no whole region
  std::vector<std::uint64_t> attached;  // the whole regions it reaches
};

std::size_t Root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::vector<PatchedComponent> PatchRegions(
    VoxelMap& map, const std::vector<std::uint64_t>& starts,
    const absl::flat_hash_map<std::uint64_t, const std::vector<std::uint64_t>*>& whole,
    const std::vector<std::uint64_t>& whole_ids, const RegionGrowingSettings& settings, std::uint32_t pass) {
  VoxelLookup lookup(map);
  const double min_cos = std::cos(Radians(settings.smoothness_angle_deg));
  const double max_step_m = 0.4 * map.voxel_m();
  const auto in_whole = [&](const Voxel& voxel) { return voxel.region != 0 && whole.contains(voxel.region); };
  std::vector<std::tuple<double, std::uint64_t>> seeds;
  for (const std::uint64_t key : starts) {
    const Voxel* voxel = lookup.Find(key);
    if (voxel != nullptr && IsSeedVoxel(*voxel, settings.max_curvature)) {
      seeds.emplace_back(voxel->attributes.curvature, key);
    }
  }
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());

  std::vector<Piece> pieces;
  std::vector<std::uint64_t> frontier;
  for (const auto& [curvature, seed] : seeds) {
    Voxel* seed_voxel = lookup.Find(seed);
    if (seed_voxel->grown == pass) continue;
    const bool seed_whole = in_whole(*seed_voxel);
    if (seed_whole && seed_voxel->dirty != pass) continue;
    Piece piece;
    seed_voxel->grown = pass;
    if (seed_whole) {
      piece.attached.push_back(seed_voxel->region);
    } else {
      piece.voxels.push_back(seed);
    }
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
            if (next == nullptr || !IsSeedVoxel(*next, settings.max_curvature)) continue;
            const bool next_whole = in_whole(*next);
            // A whole region's voxel is recorded however often it is reached: two pieces reaching it are one.
            if (next->grown == pass && !next_whole) continue;
            if (!JoinsInGrowth(current.attributes, next->attributes, min_cos, max_step_m)) continue;
            if (next_whole) {
              piece.attached.push_back(next->region);
              if (next->dirty != pass || next->grown == pass) continue;
            } else {
              piece.voxels.push_back(next_key);
            }
            next->grown = pass;
            frontier.push_back(next_key);
          }
        }
      }
    }
    std::sort(piece.attached.begin(), piece.attached.end());
    piece.attached.erase(std::unique(piece.attached.begin(), piece.attached.end()), piece.attached.end());
    pieces.push_back(std::move(piece));
  }

  // Pieces reaching the same whole region are one component; a whole region no piece reaches is one alone.
  const std::size_t regions = whole_ids.size();
  std::vector<std::size_t> parent(regions + pieces.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto region_index = [&](std::uint64_t id) {
    return static_cast<std::size_t>(std::lower_bound(whole_ids.begin(), whole_ids.end(), id) - whole_ids.begin());
  };
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    for (const std::uint64_t id : pieces[p].attached) {
      const std::size_t a = Root(parent, regions + p);
      const std::size_t b = Root(parent, region_index(id));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::size_t> component_of(parent.size(), ~std::size_t{0});
  std::vector<PatchedComponent> components;
  for (std::size_t i = 0; i < parent.size(); ++i) {
    const std::size_t root = Root(parent, i);
    if (component_of[root] == ~std::size_t{0}) {
      component_of[root] = components.size();
      components.emplace_back();
    }
    PatchedComponent& component = components[component_of[root]];
    if (i < regions) {
      component.whole_regions.push_back(whole_ids[i]);
      // Less the voxels that no longer grow a region (the region stays connected without them, see SplitRegions).
      for (const std::uint64_t key : *whole.at(whole_ids[i])) {
        const Voxel* voxel = lookup.Find(key);
        if (voxel != nullptr && voxel->region == whole_ids[i] && IsSeedVoxel(*voxel, settings.max_curvature)) {
          component.voxels.push_back(key);
        }
      }
    } else {
      const Piece& piece = pieces[i - regions];
      component.voxels.insert(component.voxels.end(), piece.voxels.begin(), piece.voxels.end());
    }
  }
  std::vector<PatchedComponent> kept;
  for (PatchedComponent& component : components) {
    if (component.voxels.empty()) continue;
    if (component.whole_regions.empty() && static_cast<int>(component.voxels.size()) < settings.min_region_voxels) {
      continue;
    }
    std::sort(component.voxels.begin(), component.voxels.end());
    component.voxels.erase(std::unique(component.voxels.begin(), component.voxels.end()), component.voxels.end());
    kept.push_back(std::move(component));
  }
  return kept;
}

}  // namespace vantage::thermal_model
