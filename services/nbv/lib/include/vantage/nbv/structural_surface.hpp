#pragma once

#include <cstdint>
#include <vector>

#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

// The structural surface of the occupancy map (walls and columns, floor, ceiling), as 0.4 m voxel faces: MoPATD's
// structural elements, which the thermal survey is about. A face is the side of an occupied voxel that looks into a
// free one, so the two faces of a wall between rooms are told apart even when both lie in one voxel.
struct StructuralSurface {
  // Per voxel, bit `side` set when that face is structural (side = 2 * axis + 1 for the face whose outward normal
  // points down that axis, as in surface_gain.cpp).
  std::vector<std::uint8_t> faces;
  int floor_layer = -1;        // the voxel layer the floor lies in (the most common lowest occupied layer of a column)
  int ceiling_layer = -1;      // ... and the ceiling (the most common highest one above the scanner)
  std::size_t face_count = 0;  // of occupied voxels
  std::size_t frontier_face_count = 0;  // of unknown voxels (see ClassifyStructuralSurface)
  bool Has(std::size_t voxel, int side) const { return (faces[voxel] >> side & 1u) != 0; }
};

// Classifies without labels or planes, from the shape of the free space: floor faces look up from the floor layer
// (or the one above it, when the floor's points straddle two), ceiling faces look down from the ceiling layer (or
// the one below); wall faces look sideways from a column of voxels that is occupied over at least
// `wall_min_occupied_share` of its known voxels between the floor and the ceiling (furniture, ducts and pipes leave
// free space above or below them, a door lintel below it). `scanner_height_m`: the ceiling lies above it.
// Unknown voxels between the floor and ceiling layers count with their faces that look into free space: the edge of
// the explored space, where structure may still be (MoPATD's potential structural elements). Without them a room seen
// only through its door would look finished: the thermal shots of that scan sense most of the little the laser saw.
// A scan resolves them; one the thermal rays met and no scan resolved (inside a solid) counts as sensed.
StructuralSurface ClassifyStructuralSurface(const VoxelGrid& grid, double wall_min_occupied_share,
                                            double scanner_height_m);

}  // namespace vantage::nbv
