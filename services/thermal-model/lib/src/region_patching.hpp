#pragma once

#include <cstdint>
#include <vector>

#include <absl/container/flat_hash_map.h>

#include "vantage/thermal_model/region_growing.hpp"
#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// Region growing after a change that left some regions connected as they were (plane_map_update.cpp): the connected
// components of growth's relation that hold a changed voxel or such a region, found without walking those regions.
struct PatchedComponent {
  std::vector<std::uint64_t> voxels;         // the whole component, ascending
  std::vector<std::uint64_t> whole_regions;  // ids of the old regions it holds, ascending
};

// `starts`: the changed voxels and the voxels of the regions to grow again from scratch. `whole`: the regions still
// connected as they were (id → voxels, ascending), a voxel's `region` telling which it is in; growth does not walk
// them, only records which it reaches, except from their voxels marked `dirty == pass` (they may have gained
// neighbours). Each whole region ends in exactly one component. A component holding no whole region and fewer than
// min_region_voxels voxels is dropped. `whole_ids` lists whole's keys ascending (the order results come in).
std::vector<PatchedComponent> PatchRegions(
    VoxelMap& map, const std::vector<std::uint64_t>& starts,
    const absl::flat_hash_map<std::uint64_t, const std::vector<std::uint64_t>*>& whole,
    const std::vector<std::uint64_t>& whole_ids, const RegionGrowingSettings& settings, std::uint32_t pass);

}  // namespace vantage::thermal_model
