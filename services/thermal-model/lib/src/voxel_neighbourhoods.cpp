#include "vantage/thermal_model/voxel_neighbourhoods.hpp"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace vantage::thermal_model {

void VoxelNeighbourhoods::Gather(VoxelMap& map, const std::vector<std::uint64_t>& keys, double rings) {
  std::vector<Eigen::Vector3i> offsets = SphereOffsets(rings);
  // Nearest first, so a caller that wants fewer rings stops at the first offset beyond them.
  std::stable_sort(offsets.begin(), offsets.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return a.squaredNorm() < b.squaredNorm();
  });
  std::vector<std::uint64_t> shifts;
  for (const Eigen::Vector3i& offset : offsets) shifts.push_back(NeighbourKey(0, offset.x(), offset.y(), offset.z()));
  stride_ = offsets.size();
  voxels_.resize(keys.size());
  counts_.resize(keys.size());
  neighbours_.resize(keys.size() * stride_);
  squared_rings_.resize(keys.size() * stride_);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, keys.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      VoxelLookup lookup(map);
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        voxels_[i] = lookup.Find(keys[i]);
                        if (voxels_[i] == nullptr) continue;
                        std::size_t found = 0;
                        for (std::size_t o = 0; o < shifts.size(); ++o) {
                          Voxel* neighbour = lookup.Find(keys[i] + shifts[o]);
                          if (neighbour == nullptr) continue;
                          neighbours_[i * stride_ + found] = neighbour;
                          squared_rings_[i * stride_ + found] = static_cast<std::uint8_t>(offsets[o].squaredNorm());
                          ++found;
                        }
                        counts_[i] = static_cast<std::uint16_t>(found);
                      }
                    });
}

}  // namespace vantage::thermal_model
