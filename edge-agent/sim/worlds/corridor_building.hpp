#pragma once

#include <cstdint>

#include "sim/worlds/world.hpp"

namespace vantage::sim {

// A parametric building: a corridor along x with a row of rooms on each side, each room opening onto the corridor
// through a door, neighbouring rooms joined by doors (open or closed alternately), a grid of columns with beams over
// each column row in every room, a duct and pipes along the corridor, windows high in the outer walls and seeded
// shelving and crates.
struct CorridorBuildingSettings {
  int rooms_per_side = 2;
  double room_length_m = 20.0;  // along x
  double room_depth_m = 9.1;    // along y
  double corridor_width_m = 3.0;
  double height_m = 3.15;
  double wall_thickness_m = 0.2;
  int columns_along = 3;  // per room
  int columns_across = 2;
  double column_side_m = 0.5;
  double beam_depth_m = 0.45;
  int shelves_per_room = 3;
  int crates_per_room = 2;
};

World MakeCorridorBuilding(const std::string& name, const CorridorBuildingSettings& settings, std::uint64_t seed);

}  // namespace vantage::sim
