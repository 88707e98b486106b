#pragma once

#include <cstdint>
#include <vector>

#include "vantage/thermal_model/plane_map_settings.hpp"
#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// What an incremental update that tolerates small changes (PlaneMapSettings::exact_incremental false) re-derives and
// re-grows; plane_map_update.cpp explains the scheme.

// The changed keys, ascending, whose voxel is new or gone, or whose sums moved past the rederive_* tolerances since
// its attributes were derived.
std::vector<std::uint64_t> SignificantChanges(const VoxelMap& map, const std::vector<std::uint64_t>& changed,
                                              const PlaneMapSettings& settings);

// The voxels within `rings` voxels (centre to centre) of `keys`, the keys' own included, ascending; each is marked
// `derived = pass` (so a voxel near many keys is listed once).
std::vector<std::uint64_t> VoxelsNear(VoxelMap& map, const std::vector<std::uint64_t>& keys, double rings,
                                      std::uint32_t pass);

// After `derived` were derived again (`before` holds their attributes from before, in the same order): the keys whose
// change matters to region growing: the significant ones (ascending), and those whose outlier verdict or seed status
// flipped or whose normal turned more than regrow_normal_deg. The others get their attributes from before back, so
// that what region growing and the plane fits see changes only at the keys returned.
std::vector<std::uint64_t> KeepSmallChanges(VoxelMap& map, const std::vector<std::uint64_t>& derived,
                                            const std::vector<VoxelAttributes>& before,
                                            const std::vector<std::uint64_t>& significant,
                                            const PlaneMapSettings& settings);

// Marks `dirty = pass` the voxels at `keys` and next to them (26-neighbours): a region holding one can have changed.
void MarkDirty(VoxelMap& map, const std::vector<std::uint64_t>& keys, std::uint32_t pass);

}  // namespace vantage::thermal_model
