#pragma once

#include <cstdint>
#include <vector>

#include "vantage/thermal_model/voxel_map.hpp"

namespace vantage::thermal_model {

// The occupied voxels within `rings` voxels (centre to centre) of each of `keys`, looked up once in the voxel hash
// and shared by the outlier removal and the normals, which would otherwise repeat the same look-ups three times.
// Valid while the map gains or loses no voxel. Kept from update to update, so its buffers (tens of MB for a scan's
// voxels) are not allocated and faulted in again each time.
class VoxelNeighbourhoods {
 public:
  void Gather(VoxelMap& map, const std::vector<std::uint64_t>& keys, double rings);

  std::size_t size() const { return voxels_.size(); }
  Voxel* voxel(std::size_t i) const { return voxels_[i]; }  // nullptr when the key has no voxel
  // Neighbour j of voxel i and its squared offset in voxels (1 for a face neighbour, 2 for an edge one...).
  std::size_t count(std::size_t i) const { return counts_[i]; }
  Voxel* neighbour(std::size_t i, std::size_t j) const { return neighbours_[i * stride_ + j]; }
  int squared_rings(std::size_t i, std::size_t j) const { return squared_rings_[i * stride_ + j]; }

 private:
  std::size_t stride_ = 0;
  std::vector<Voxel*> voxels_;
  std::vector<std::uint16_t> counts_;
  std::vector<Voxel*> neighbours_;
  std::vector<std::uint8_t> squared_rings_;
};

}  // namespace vantage::thermal_model
