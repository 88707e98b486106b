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

#include <absl/container/flat_hash_set.h>
#include <tbb/parallel_for.h>

#include "plane_map_state.hpp"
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

// A grown region's plane: RANSAC, the least-squares refit, the support; nullopt when too little of it is planar.
std::optional<PlaneRegion> FitRegion(VoxelMap& map, std::vector<std::uint64_t> voxels, const PlaneMapSettings& settings,
                                     int support_rings, std::uint64_t inlier_tag) {
  PlaneRegion region;
  region.id = voxels.front();
  region.voxels = std::move(voxels);
  const std::optional<PlaneFit> fit =
      RansacPlane(map, region.voxels, settings.ransac_distance_m, settings.ransac_iterations, region.inliers);
  if (!fit || static_cast<int>(region.inliers.size()) < settings.min_region_voxels) return std::nullopt;
  region.fit = *fit;
  VoxelLookup lookup(map);
  for (const std::uint64_t key : region.inliers) lookup.Find(key)->inlier_tag = inlier_tag;
  region.support = PlaneSupport(map, region.inliers, region.fit, settings.ransac_distance_m, support_rings, inlier_tag);
  region.support_centroids.reserve(region.support.size());
  for (const std::uint64_t key : region.support) {
    region.support_centroids.push_back(lookup.Find(key)->attributes.centroid);
  }
  region.box_min = region.box_max = region.support_centroids.front();
  for (const Eigen::Vector3d& p : region.support_centroids) {
    region.box_min = region.box_min.cwiseMin(p);
    region.box_max = region.box_max.cwiseMax(p);
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const std::uint64_t key : region.inliers) sum += lookup.Find(key)->attributes.centroid;
  region.centroid = sum / static_cast<double>(region.inliers.size());
  return region;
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

  // 1. Which voxels' attributes can have changed, and which regions with them.
  KeySet changed_blocks;
  for (const std::uint64_t key : changed) changed_blocks.insert(VoxelMap::BlockKey(key));
  const KeySet derive_blocks = Dilate(changed_blocks);
  const KeySet region_blocks = Dilate(derive_blocks);
  std::vector<std::uint64_t> derive;
  for (const std::uint64_t key : map.Keys()) {
    if (derive_blocks.contains(VoxelMap::BlockKey(key))) derive.push_back(key);
  }
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());

  // 2. Voxel filter's sums → centroids, statistical outlier removal, normals (III.B).
  RefreshCentroids(map, changed);
  {
    const OutlierSettings outliers{settings.outlier_neighbours, settings.outlier_stddev, kOutlierSearchRings};
    state.neighbourhoods.Gather(map, derive,
                                std::max(kOutlierSearchRings, settings.normal_radius_m / settings.voxel_size_m));
    RemoveStatisticalOutliers(state.neighbourhoods, map.voxel_m(), outliers);
    EstimateNormals(state.neighbourhoods, map.voxel_m(), settings.normal_radius_m);
  }
  lap(stats.normals_s);

  // 3. Region growing from the re-derived voxels and the voxels of the regions near them; RANSAC per region.
  std::vector<std::uint64_t> starts = derive;
  KeySet removed_regions;
  for (const auto& [id, region] : state.regions) {
    if (!Touches(region, region_blocks)) continue;
    removed_regions.insert(id);
    starts.insert(starts.end(), region.voxels.begin(), region.voxels.end());
  }
  for (const std::uint64_t id : removed_regions) state.regions.erase(id);
  std::vector<std::vector<std::uint64_t>> grown =
      GrowRegions(map, starts, {settings.smoothness_angle_deg, settings.max_curvature, settings.min_region_voxels},
                  ++state.growth_pass);
  lap(stats.growing_s);
  std::vector<std::optional<PlaneRegion>> fitted(grown.size());
  tbb::parallel_for(std::size_t{0}, grown.size(), [&](std::size_t i) {
    fitted[i] =
        FitRegion(map, std::move(grown[i]), settings, support_rings, std::uint64_t{state.growth_pass} << 32 | i);
  });
  std::vector<std::uint64_t> new_regions;
  for (auto& region : fitted) {
    if (!region) continue;
    new_regions.push_back(region->id);
    state.regions.emplace(region->id, std::move(*region));
  }
  lap(stats.fitting_s);

  // 4. Merge groups to redo: those that lost a region, and those coplanar and touching a new region.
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

  // 5. Each new group's planes: projection, concave hull, Douglas–Peucker.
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

  // 6. Labels: the building's levels are the whole map's, so every plane is labelled again (it is cheap).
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
