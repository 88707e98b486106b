// The incremental step of the plane map: what a change of some voxels' sums can change, and only that, is derived
// again. Every derived quantity depends on a bounded neighbourhood of voxels, so it is enough to redo:
//  - the outlier verdicts and normals within 8 voxels of a change (they reach 2 + 1 + 3 = 6): all voxels of the
//    blocks of 8³ voxels around the changed voxels' blocks;
//  - the regions that hold or border such a voxel (one block further), grown again from their voxels and the
//    re-derived ones, since region growing's regions are connected components and cannot reach further;
//  - the merge groups holding a re-grown region or coplanar and touching a new one, and their planes.
// The rest is kept as it is, so the result equals a build from scratch of the same scans at the same poses.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <utility>

#include <absl/container/flat_hash_set.h>
#include <tbb/parallel_for.h>

#include "plane_map_changes.hpp"
#include "plane_map_state.hpp"
#include "plane_region_fit.hpp"
#include "region_patching.hpp"
#include "vantage/geometry/angles.hpp"
#include "vantage/thermal_model/normal_estimation.hpp"
#include "vantage/thermal_model/plane_labels.hpp"
#include "vantage/thermal_model/plane_outline.hpp"
#include "vantage/thermal_model/plane_support.hpp"
#include "vantage/thermal_model/ransac_plane.hpp"
#include "vantage/thermal_model/region_growing.hpp"
#include "vantage/thermal_model/statistical_outlier_removal.hpp"

namespace vantage::thermal_model {
namespace {

using KeySet = absl::flat_hash_set<std::uint64_t>;

constexpr double kOutlierSearchRings = 2.0;
constexpr double kSameOrientationCos = 0.9;
// Re-deriving within 3 voxels of a significant change covers the voxels whose outlier distances (2 voxels) and
// normals (2 voxels) take its centroid in, and a ring of the outlier verdicts that take their distances in.
constexpr double kDeriveRings = 3.0;

KeySet Dilate(const KeySet& blocks) {
  KeySet dilated;
  dilated.reserve(blocks.size() * 4);
  for (const std::uint64_t block : blocks) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) dilated.insert(NeighbourKey(block, dx, dy, dz));
      }
    }
  }
  return dilated;
}

bool Touches(const PlaneRegion& region, const KeySet& blocks) {
  const auto inside = [&](std::uint64_t key) { return blocks.contains(VoxelMap::BlockKey(key)); };
  return std::any_of(region.voxels.begin(), region.voxels.end(), inside) ||
         std::any_of(region.support.begin(), region.support.end(), inside);
}

enum class RegionChange { kNone, kTouched, kLost };

// Whether a region's voxels or support hold a voxel marked dirty in this pass (touched) or one that is gone (lost).
RegionChange ChangeOf(const VoxelMap& map, const PlaneRegion& region, std::uint32_t pass) {
  ConstVoxelLookup lookup(map);
  RegionChange change = RegionChange::kNone;
  for (const auto* keys : {&region.voxels, &region.support}) {
    for (const std::uint64_t key : *keys) {
      const Voxel* voxel = lookup.Find(key);
      if (voxel == nullptr) return RegionChange::kLost;
      if (voxel->dirty == pass) change = RegionChange::kTouched;
    }
  }
  return change;
}

bool IsSeed(const VoxelAttributes& attributes, double max_curvature) {
  return attributes.kept && attributes.has_normal && attributes.curvature < max_curvature;
}

// Whether the voxels `targets` of region `region` are connected through growth within kAroundVoxels voxels of `key` (Chebyshev)
// (seeds of that region only): then what changed at `key` cannot have split the region.
constexpr int kAroundVoxels = 3;

bool ConnectedAround(ConstVoxelLookup& lookup, std::uint64_t key, std::uint64_t region,
                     const std::vector<std::uint64_t>& targets, double min_cos, double max_step_m,
                     double max_curvature) {
  if (targets.size() < 2) return true;
  const Eigen::Vector3i centre = VoxelIndex(key);
  const auto inside = [&](std::uint64_t k) { return (VoxelIndex(k) - centre).cwiseAbs().maxCoeff() <= kAroundVoxels; };
  std::vector<std::uint64_t> reached{targets.front()};
  std::vector<std::uint64_t> frontier{targets.front()};
  while (!frontier.empty()) {
    const std::uint64_t current_key = frontier.back();
    frontier.pop_back();
    const Voxel& current = *lookup.Find(current_key);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const std::uint64_t next_key = NeighbourKey(current_key, dx, dy, dz);
          if (next_key == current_key || !inside(next_key) ||
              std::find(reached.begin(), reached.end(), next_key) != reached.end()) {
            continue;
          }
          const Voxel* next = lookup.Find(next_key);
          if (next == nullptr || next->region != region || !IsSeed(next->attributes, max_curvature) ||
              !JoinsInGrowth(current.attributes, next->attributes, min_cos, max_step_m)) {
            continue;
          }
          reached.push_back(next_key);
          frontier.push_back(next_key);
        }
      }
    }
  }
  return std::all_of(targets.begin(), targets.end(), [&](std::uint64_t target) {
    return std::find(reached.begin(), reached.end(), target) != reached.end();
  });
}

// The regions a changed voxel can have split: it was in one and no longer grows it, or it no longer joins a
// neighbour in that region that it joined before (`before` holds the attributes of `derived` before this update),
// and the voxels it joined are not connected around it without that.
KeySet SplitRegions(VoxelMap& map, const std::vector<std::uint64_t>& changed,
                    const std::vector<std::uint64_t>& derived, const std::vector<VoxelAttributes>& before,
                    const std::map<std::uint64_t, PlaneRegion>& regions, const PlaneMapSettings& settings) {
  const double min_cos = std::cos(Radians(settings.smoothness_angle_deg));
  const double max_step_m = 0.4 * map.voxel_m();
  const auto before_of = [&](std::uint64_t key, const Voxel& voxel) -> const VoxelAttributes& {
    const auto found = std::lower_bound(derived.begin(), derived.end(), key);
    return found != derived.end() && *found == key ? before[static_cast<std::size_t>(found - derived.begin())]
                                                   : voxel.attributes;
  };
  ConstVoxelLookup lookup(std::as_const(map));
  VoxelLookup map_for_detach(map);
  KeySet split;
  std::vector<std::uint64_t> targets;
  for (const std::uint64_t key : changed) {
    const Voxel* voxel = lookup.Find(key);
    if (voxel == nullptr || voxel->region == 0 || split.contains(voxel->region) || !regions.contains(voxel->region)) {
      continue;
    }
    const VoxelAttributes& was = before_of(key, *voxel);
    const bool seed = IsSeed(voxel->attributes, settings.max_curvature);
    bool broken = !seed;
    targets.clear();
    if (seed) targets.push_back(key);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const std::uint64_t next_key = NeighbourKey(key, dx, dy, dz);
          const Voxel* next = lookup.Find(next_key);
          if (next == nullptr || next == voxel || next->region != voxel->region) continue;
          // One that is no longer a seed is a changed voxel too, and checked as one.
          if (!IsSeed(next->attributes, settings.max_curvature)) continue;
          if (!JoinsInGrowth(was, before_of(next_key, *next), min_cos, max_step_m)) continue;
          targets.push_back(next_key);
          broken = broken || !seed || !JoinsInGrowth(voxel->attributes, next->attributes, min_cos, max_step_m);
        }
      }
    }
    if (!broken || (seed && ConnectedAround(lookup, key, voxel->region, targets, min_cos, max_step_m,
                                            settings.max_curvature))) {
      continue;
    }
    // Without this voxel: if the rest around it is still connected, the voxel alone leaves the region (it is grown
    // again as a changed voxel and joins whatever it now joins).
    const std::uint64_t region = voxel->region;
    map_for_detach.Find(key)->region = 0;
    if (seed) targets.erase(targets.begin());
    if (!ConnectedAround(lookup, key, region, targets, min_cos, max_step_m, settings.max_curvature)) {
      split.insert(region);
    }
  }
  return split;
}

MergeSettings MergeSettingsOf(const PlaneMapSettings& settings) {
  return {settings.merge_angle_deg, settings.merge_offset_m, settings.closing_gap_m};
}

std::size_t Overlap(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
  std::size_t common = 0;
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i < *j) {
      ++i;
    } else if (*j < *i) {
      ++j;
    } else {
      ++common;
      ++i;
      ++j;
    }
  }
  return common;
}

// Planes that persist keep their ids: each new plane takes the id of the dissolved plane it shares most inlier voxels
// with (then the nearest centroid), greedily from the largest overlap; the rest get new ids.
void CarryIds(const std::vector<PlaneGroup>& dissolved, std::vector<PlaneGroup>& created, std::uint32_t& next_id) {
  struct Candidate {
    std::size_t overlap;
    double distance_m;
    std::size_t group;
    std::size_t plane;
    std::size_t old_group;
    std::size_t old_plane;
  };
  std::vector<Candidate> candidates;
  for (std::size_t g = 0; g < created.size(); ++g) {
    for (std::size_t og = 0; og < dissolved.size(); ++og) {
      // Only a plane of about the same orientation can be the same plane: the rest share at most an edge's voxels,
      // and skipping them spares merging every pair of inlier lists.
      if (created[g].planes.empty() || dissolved[og].planes.empty() ||
          created[g].planes.front().normal.dot(dissolved[og].planes.front().normal) < kSameOrientationCos) {
        continue;
      }
      const std::size_t overlap = Overlap(created[g].inliers, dissolved[og].inliers);
      if (overlap == 0) continue;
      for (std::size_t p = 0; p < created[g].planes.size(); ++p) {
        for (std::size_t op = 0; op < dissolved[og].planes.size(); ++op) {
          const double distance = (created[g].planes[p].centroid - dissolved[og].planes[op].centroid).norm();
          candidates.push_back({overlap, distance, g, p, og, op});
        }
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.overlap != b.overlap) return a.overlap > b.overlap;
    if (a.distance_m != b.distance_m) return a.distance_m < b.distance_m;
    return std::tie(a.group, a.plane, a.old_group, a.old_plane) < std::tie(b.group, b.plane, b.old_group, b.old_plane);
  });
  KeySet used_ids;
  KeySet assigned;
  for (const Candidate& c : candidates) {
    const std::uint32_t id = dissolved[c.old_group].planes[c.old_plane].id;
    const std::uint64_t slot = std::uint64_t{c.group} << 32 | c.plane;
    if (used_ids.contains(id) || assigned.contains(slot)) continue;
    created[c.group].planes[c.plane].id = id;
    used_ids.insert(id);
    assigned.insert(slot);
  }
  for (std::size_t g = 0; g < created.size(); ++g) {
    for (std::size_t p = 0; p < created[g].planes.size(); ++p) {
      if (!assigned.contains(std::uint64_t{g} << 32 | p)) created[g].planes[p].id = next_id++;
    }
  }
}

}  // namespace

PlaneUpdateStats UpdateSegmentation(PlaneMapState& state, std::vector<std::uint64_t> changed) {
  const auto start = std::chrono::steady_clock::now();
  PlaneUpdateStats stats;
  auto lap_start = start;
  const auto lap = [&lap_start](double& phase_s) {
    const auto now = std::chrono::steady_clock::now();
    phase_s = std::chrono::duration<double>(now - lap_start).count();
    lap_start = now;
  };
  const PlaneMapSettings& settings = state.settings;
  VoxelMap& map = state.voxels;
  const int support_rings = std::max(1, static_cast<int>(std::ceil(settings.normal_radius_m / settings.voxel_size_m)));

  const std::uint32_t pass = ++state.growth_pass;
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  const OutlierSettings outliers{settings.outlier_neighbours, settings.outlier_stddev, kOutlierSearchRings};
  const auto derive_attributes = [&](const std::vector<std::uint64_t>& derive) {
    state.neighbourhoods.Gather(map, derive,
                                std::max(kOutlierSearchRings, settings.normal_radius_m / settings.voxel_size_m));
    RemoveStatisticalOutliers(state.neighbourhoods, map.voxel_m(), outliers);
    EstimateNormals(state.neighbourhoods, map.voxel_m(), settings.normal_radius_m);
  };

  // 1. Voxel filter's sums → centroids, statistical outlier removal, normals (III.B), where they can have changed;
  // then the regions to grow again and where growing starts.
  std::vector<std::uint64_t> starts;
  std::map<std::uint64_t, PlaneRegion> old_regions;  // the regions replaced, by id
  std::vector<std::uint64_t> whole_ids;              // those of them still connected as they were
  if (settings.exact_incremental) {
    KeySet changed_blocks;
    for (const std::uint64_t key : changed) changed_blocks.insert(VoxelMap::BlockKey(key));
    const KeySet derive_blocks = Dilate(changed_blocks);
    const KeySet region_blocks = Dilate(derive_blocks);
    for (const std::uint64_t key : map.Keys()) {
      if (derive_blocks.contains(VoxelMap::BlockKey(key))) starts.push_back(key);
    }
    RefreshCentroids(map, changed);
    derive_attributes(starts);
    stats.voxels_rederived = starts.size();
    for (auto it = state.regions.begin(); it != state.regions.end();) {
      if (Touches(it->second, region_blocks)) {
        old_regions.insert(state.regions.extract(it++));
      } else {
        ++it;
      }
    }
  } else {
    const std::vector<std::uint64_t> significant = SignificantChanges(map, changed, settings);
    const std::vector<std::uint64_t> derive = VoxelsNear(map, significant, kDeriveRings, pass);
    std::vector<VoxelAttributes> before(derive.size());
    {
      VoxelLookup lookup(map);
      for (std::size_t i = 0; i < derive.size(); ++i) before[i] = lookup.Find(derive[i])->attributes;
    }
    RefreshCentroids(map, significant);
    derive_attributes(derive);
    starts = KeepSmallChanges(map, derive, before, significant, settings);
    stats.voxels_rederived = derive.size();
    MarkDirty(map, starts, pass);
    const KeySet split = SplitRegions(map, starts, derive, before, state.regions, settings);
    for (auto it = state.regions.begin(); it != state.regions.end();) {
      const RegionChange change = ChangeOf(map, it->second, pass);
      if (change == RegionChange::kNone) {
        ++it;
        continue;
      }
      if (change == RegionChange::kTouched && !split.contains(it->first)) whole_ids.push_back(it->first);
      old_regions.insert(state.regions.extract(it++));
    }
  }
  stats.voxels_significant = starts.size();
  lap(stats.normals_s);

  // 2. Region growing from the changed voxels and the voxels of the regions near them; RANSAC per region (a least
  // squares refit for a region that holds old ones whole).
  absl::flat_hash_map<std::uint64_t, const std::vector<std::uint64_t>*> whole;
  for (const std::uint64_t id : whole_ids) whole.emplace(id, &old_regions.at(id).voxels);
  KeySet removed_regions;
  for (const auto& [id, region] : old_regions) {
    removed_regions.insert(id);
    if (!whole.contains(id)) starts.insert(starts.end(), region.voxels.begin(), region.voxels.end());
  }
  const RegionGrowingSettings growing{settings.smoothness_angle_deg, settings.max_curvature,
                                      settings.min_region_voxels};
  std::vector<PatchedComponent> grown;
  if (settings.exact_incremental) {
    for (std::vector<std::uint64_t>& voxels : GrowRegions(map, starts, growing, pass)) {
      grown.push_back({std::move(voxels), {}});
    }
  } else {
    grown = PatchRegions(map, starts, whole, whole_ids, growing, pass);
  }
  lap(stats.growing_s);
  std::vector<std::optional<PlaneRegion>> fitted(grown.size());
  tbb::parallel_for(std::size_t{0}, grown.size(), [&](std::size_t i) {
    const std::uint64_t tag = std::uint64_t{pass} << 32 | i;
    if (grown[i].whole_regions.empty()) {
      fitted[i] = FitRegion(map, std::move(grown[i].voxels), settings, support_rings, tag);
      return;
    }
    std::vector<const PlaneRegion*> old;
    for (const std::uint64_t id : grown[i].whole_regions) old.push_back(&old_regions.at(id));
    fitted[i] = RefitRegion(map, std::move(grown[i].voxels), old, settings, support_rings, tag, pass);
  });
  {
    VoxelLookup lookup(map);
    for (const auto& [id, region] : old_regions) {
      for (const std::uint64_t key : region.voxels) {
        Voxel* voxel = lookup.Find(key);
        if (voxel != nullptr && voxel->region == id) voxel->region = 0;
      }
    }
    for (const auto& region : fitted) {
      if (!region) continue;
      for (const std::uint64_t key : region->voxels) lookup.Find(key)->region = region->id;
    }
  }
  std::vector<std::uint64_t> new_regions;
  for (auto& region : fitted) {
    if (!region) continue;
    new_regions.push_back(region->id);
    state.regions.emplace(region->id, std::move(*region));
  }
  lap(stats.fitting_s);

  // 3. Merge groups to redo: those that lost a region, and those coplanar and touching a new region.
  const MergeSettings merge = MergeSettingsOf(settings);
  std::vector<bool> dissolve(state.groups.size(), false);
  for (std::size_t g = 0; g < state.groups.size(); ++g) {
    for (const std::uint64_t id : state.groups[g].regions) {
      if (removed_regions.contains(id)) dissolve[g] = true;
    }
    if (dissolve[g]) continue;
    for (const std::uint64_t id : state.groups[g].regions) {
      const PlaneRegion& old_region = state.regions.at(id);
      for (const std::uint64_t new_id : new_regions) {
        const PlaneRegion& new_region = state.regions.at(new_id);
        if (Coplanar(old_region, new_region, merge) && Touching(old_region, new_region, merge)) dissolve[g] = true;
      }
      if (dissolve[g]) break;
    }
  }
  std::vector<PlaneGroup> dissolved;
  std::vector<PlaneGroup> kept_groups;
  std::vector<std::uint64_t> regroup = new_regions;
  for (std::size_t g = 0; g < state.groups.size(); ++g) {
    if (!dissolve[g]) {
      kept_groups.push_back(std::move(state.groups[g]));
      continue;
    }
    for (const std::uint64_t id : state.groups[g].regions) {
      if (!removed_regions.contains(id)) regroup.push_back(id);
    }
    dissolved.push_back(std::move(state.groups[g]));
  }
  std::sort(regroup.begin(), regroup.end());
  std::vector<const PlaneRegion*> regroup_regions;
  for (const std::uint64_t id : regroup) regroup_regions.push_back(&state.regions.at(id));
  const std::vector<std::vector<std::size_t>> merged = MergeGroups(regroup_regions, merge);
  lap(stats.merging_s);

  // 4. Each new group's planes: projection, concave hull, Douglas–Peucker.
  std::vector<PlaneGroup> created(merged.size());
  tbb::parallel_for(std::size_t{0}, merged.size(), [&](std::size_t g) {
    std::vector<const PlaneRegion*> members;
    for (const std::size_t index : merged[g]) {
      members.push_back(regroup_regions[index]);
      created[g].regions.push_back(regroup_regions[index]->id);
      const auto& inliers = regroup_regions[index]->inliers;
      created[g].inliers.insert(created[g].inliers.end(), inliers.begin(), inliers.end());
    }
    std::sort(created[g].inliers.begin(), created[g].inliers.end());
    created[g].inliers.erase(std::unique(created[g].inliers.begin(), created[g].inliers.end()),
                             created[g].inliers.end());
    created[g].planes = OutlinePlanes(map, members, settings);
  });
  CarryIds(dissolved, created, state.next_id);
  lap(stats.outline_s);

  std::size_t changed_planes = 0;
  KeySet surviving_ids;
  for (const PlaneGroup& group : created) {
    changed_planes += group.planes.size();
    for (const Plane& plane : group.planes) surviving_ids.insert(plane.id);
  }
  for (const PlaneGroup& group : dissolved) {
    for (const Plane& plane : group.planes) changed_planes += surviving_ids.contains(plane.id) ? 0 : 1;
  }
  for (PlaneGroup& group : created) kept_groups.push_back(std::move(group));
  state.groups = std::move(kept_groups);

  // 5. Labels: the building's levels are the whole map's, so every plane is labelled again (it is cheap).
  state.planes.clear();
  for (const PlaneGroup& group : state.groups)
    state.planes.insert(state.planes.end(), group.planes.begin(), group.planes.end());
  LabelPlanes(state.planes);
  std::sort(state.planes.begin(), state.planes.end(), [](const Plane& a, const Plane& b) { return a.id < b.id; });
  lap(stats.labels_s);

  stats.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.planes = state.planes.size();
  stats.planes_changed = changed_planes;
  stats.voxels = map.size();
  return stats;
}

}  // namespace vantage::thermal_model
