#pragma once

#include <cstdint>
#include <string>

#include "drivers/base.hpp"
#include "sim/floor_grid.hpp"
#include "sim/mesh.hpp"

namespace vantage::sim {

// A simulated building: its ground-truth surface and where a base can stand.
struct World {
  std::string name;
  std::uint64_t seed = 0;
  TriangleMesh mesh;
  FloorGrid floor;
  drivers::Waypoint default_start;  // a free spot for the base
};

// The base's footprint (a Volta: 0.52 m long, 0.365 m wide) plus a safety margin around it.
struct Footprint {
  double length_m = 0.52;
  double width_m = 0.365;
  double clearance_m = 0.03;
};

// True when (x, y) is inside the building on free floor.
bool IsFreeInterior(const World& world, double x_m, double y_m);
// True when the footprint centred at (x, y) and turned by yaw touches no wall, column or furniture.
bool FootprintFree(const World& world, double x_m, double y_m, double yaw_rad, const Footprint& footprint = {});

// Builds a named world; throws std::invalid_argument for an unknown name. Worlds: "two_rooms".
World MakeWorld(const std::string& name, std::uint64_t seed);

// Two 7 × 5 × 3 m rooms side by side, joined by an open door in a 0.2 m wall; a column and furniture placed by seed.
World MakeTwoRooms(std::uint64_t seed);

}  // namespace vantage::sim
