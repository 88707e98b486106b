#include "plane_map_changes.hpp"

#include <algorithm>
#include <cmath>

#include "vantage/geometry/angles.hpp"

namespace vantage::thermal_model {

std::vector<std::uint64_t> SignificantChanges(const VoxelMap& map, const std::vector<std::uint64_t>& changed,
                                              const PlaneMapSettings& settings) {
  const double min_view_cos = std::cos(Radians(settings.rederive_view_deg));
  const double voxel_m = map.voxel_m();
  std::vector<std::uint64_t> significant;
  ConstVoxelLookup lookup(map);
  for (const std::uint64_t key : changed) {
    const Voxel* voxel = lookup.Find(key);
    if (voxel == nullptr) {
      significant.push_back(key);
      continue;
    }
    const VoxelAttributes& derived = voxel->attributes;
    const auto count = static_cast<double>(voxel->sums.count);
    const auto derived_count = static_cast<double>(derived.count);
    // Along the normal a centroid's shift tilts the normals around it; across the surface it only resamples it.
    const Eigen::Vector3d shift = Centroid(*voxel, voxel_m) - derived.centroid;
    const double along_normal_m = derived.has_normal ? std::abs(derived.normal.dot(shift)) : shift.norm();
    const Eigen::Vector3d view = MeanView(voxel->sums);
    if (derived.count <= 0 || count > settings.rederive_count_factor * derived_count ||
        count * settings.rederive_count_factor < derived_count || along_normal_m > settings.rederive_shift_m ||
        shift.norm() > settings.rederive_slide_m || view.dot(derived.view) < min_view_cos ||
        (derived.has_normal && (view.dot(derived.normal) > 0.0) != (derived.view.dot(derived.normal) > 0.0))) {
      significant.push_back(key);
    }
  }
  std::sort(significant.begin(), significant.end());
  significant.erase(std::unique(significant.begin(), significant.end()), significant.end());
  return significant;
}

std::vector<std::uint64_t> VoxelsNear(VoxelMap& map, const std::vector<std::uint64_t>& keys, double rings,
                                      std::uint32_t pass) {
  std::vector<std::uint64_t> shifts{0};
  for (const Eigen::Vector3i& offset : SphereOffsets(rings)) {
    shifts.push_back(NeighbourKey(0, offset.x(), offset.y(), offset.z()));
  }
  std::vector<std::uint64_t> near;
  VoxelLookup lookup(map);
  for (const std::uint64_t key : keys) {
    for (const std::uint64_t shift : shifts) {
      Voxel* voxel = lookup.Find(key + shift);
      if (voxel == nullptr || voxel->derived == pass) continue;
      voxel->derived = pass;
      near.push_back(key + shift);
    }
  }
  std::sort(near.begin(), near.end());
  return near;
}

namespace {

bool MattersToGrowing(const VoxelAttributes& a, const VoxelAttributes& b, double min_normal_cos,
                      double max_curvature) {
  const bool seed_a = a.kept && a.has_normal && a.curvature < max_curvature;
  const bool seed_b = b.kept && b.has_normal && b.curvature < max_curvature;
  if (a.kept != b.kept || a.has_normal != b.has_normal || seed_a != seed_b) return true;
  return a.has_normal && a.normal.dot(b.normal) < min_normal_cos;
}

}  // namespace

std::vector<std::uint64_t> KeepSmallChanges(VoxelMap& map, const std::vector<std::uint64_t>& derived,
                                            const std::vector<VoxelAttributes>& before,
                                            const std::vector<std::uint64_t>& significant,
                                            const PlaneMapSettings& settings) {
  const double min_normal_cos = std::cos(Radians(settings.regrow_normal_deg));
  std::vector<std::uint64_t> changed;
  VoxelLookup lookup(map);
  for (std::size_t i = 0; i < derived.size(); ++i) {
    Voxel* voxel = lookup.Find(derived[i]);
    if (std::binary_search(significant.begin(), significant.end(), derived[i]) ||
        MattersToGrowing(before[i], voxel->attributes, min_normal_cos, settings.max_curvature)) {
      changed.push_back(derived[i]);
    } else {
      voxel->attributes = before[i];
    }
  }
  // The voxels that are gone: their neighbours' regions lost a voxel.
  for (const std::uint64_t key : significant) {
    if (lookup.Find(key) == nullptr) changed.push_back(key);
  }
  std::sort(changed.begin(), changed.end());
  return changed;
}

void MarkDirty(VoxelMap& map, const std::vector<std::uint64_t>& keys, std::uint32_t pass) {
  VoxelLookup lookup(map);
  for (const std::uint64_t key : keys) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          if (Voxel* voxel = lookup.Find(NeighbourKey(key, dx, dy, dz))) voxel->dirty = pass;
        }
      }
    }
  }
}

}  // namespace vantage::thermal_model
