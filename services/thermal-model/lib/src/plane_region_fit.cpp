#include "plane_region_fit.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "vantage/thermal_model/plane_support.hpp"
#include "vantage/thermal_model/ransac_plane.hpp"

namespace vantage::thermal_model {
namespace {

// The support's centroids and box, and the inliers' centroid.
void Summarise(const VoxelMap& map, PlaneRegion& region) {
  ConstVoxelLookup lookup(map);
  region.support_centroids.clear();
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
}

bool OnPlane(const Voxel& voxel, const PlaneFit& fit, double distance_m) {
  return std::abs(fit.normal.dot(voxel.attributes.centroid) - fit.offset_m) <= distance_m;
}

}  // namespace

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
  Summarise(map, region);
  return region;
}

std::optional<PlaneRegion> RefitRegion(VoxelMap& map, std::vector<std::uint64_t> voxels,
                                       const std::vector<const PlaneRegion*>& old, const PlaneMapSettings& settings,
                                       int support_rings, std::uint64_t inlier_tag, std::uint32_t pass) {
  const double distance_m = settings.ransac_distance_m;
  PlaneRegion region;
  region.id = voxels.front();
  region.voxels = std::move(voxels);
  const PlaneRegion* base = *std::max_element(old.begin(), old.end(), [](const PlaneRegion* a, const PlaneRegion* b) {
    return std::make_tuple(a->inliers.size(), b->id) < std::make_tuple(b->inliers.size(), a->id);
  });
  VoxelLookup lookup(map);
  const auto collect = [&](const PlaneFit& fit) {
    region.inliers.clear();
    for (const std::uint64_t key : region.voxels) {
      if (OnPlane(*lookup.Find(key), fit, distance_m)) region.inliers.push_back(key);
    }
  };
  std::optional<PlaneFit> fit = base->fit;
  for (int round = 0; round < 2 && fit; ++round) {
    collect(*fit);
    fit = FitPlane(map, region.inliers);
  }
  if (!fit || static_cast<int>(region.inliers.size()) < settings.min_region_voxels) return std::nullopt;
  region.fit = *fit;
  for (const std::uint64_t key : region.inliers) lookup.Find(key)->inlier_tag = inlier_tag;

  std::vector<std::uint64_t> old_inliers;
  for (const PlaneRegion* r : old) old_inliers.insert(old_inliers.end(), r->inliers.begin(), r->inliers.end());
  std::sort(old_inliers.begin(), old_inliers.end());
  std::vector<std::uint64_t> frontier;
  for (const std::uint64_t key : region.inliers) {
    if (lookup.Find(key)->dirty == pass || !std::binary_search(old_inliers.begin(), old_inliers.end(), key)) {
      frontier.push_back(key);
    }
  }
  region.support = PlaneSupport(map, frontier, region.fit, distance_m, support_rings, inlier_tag);
  region.support.insert(region.support.end(), region.inliers.begin(), region.inliers.end());
  for (const PlaneRegion* r : old) {
    for (const std::uint64_t key : r->support) {
      const Voxel* voxel = lookup.Find(key);
      // The conditions PlaneSupport puts on a support voxel, with the new plane.
      if (voxel == nullptr || voxel->inlier_tag == inlier_tag || !voxel->attributes.kept ||
          voxel->attributes.view.dot(region.fit.normal) <= 0.0 || !OnPlane(*voxel, region.fit, distance_m)) {
        continue;
      }
      region.support.push_back(key);
    }
  }
  std::sort(region.support.begin(), region.support.end());
  region.support.erase(std::unique(region.support.begin(), region.support.end()), region.support.end());
  Summarise(map, region);
  return region;
}

}  // namespace vantage::thermal_model
