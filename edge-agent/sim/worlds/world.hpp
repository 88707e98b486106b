#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/base.hpp"
#include "sim/mesh_io/mesh.hpp"
#include "sim/worlds/calibration_target.hpp"
#include "sim/worlds/floor_grid.hpp"
#include "sim/worlds/thermal_field.hpp"

namespace vantage::sim {

// A simulated building: its ground-truth surface and where a base can stand.
struct World {
  std::string name;
  std::uint64_t seed = 0;
  TriangleMesh mesh;
  FloorGrid floor;
  ThermalField thermal;                                // surface temperatures, per triangle of the mesh
  drivers::Waypoint default_start;                     // a free spot for the base
  std::vector<CalibrationTarget> calibration_targets;  // placed by PlaceCalibrationTarget; none in the built-in worlds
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

// Builds a named world; throws std::invalid_argument for an unknown name. Worlds: "two_rooms", "lab", "basement",
// "narrow", "hall", "gen:SEED" (a generated building, see generated_building.hpp) or a mesh file (see mesh_world.hpp).
// The seed places furniture in the built-in worlds; the building itself is the same for every seed. A generated
// building is the same for every seed (its own seed is in its name).
World MakeWorld(const std::string& name, std::uint64_t seed);

// Two 7 × 5 × 3 m rooms side by side, joined by an open door in a 0.2 m wall; a column and furniture placed by seed.
World MakeTwoRooms(std::uint64_t seed);
// A laboratory like BIMBot's case study: ≈ 200 m², 3.5 m high, columns, beams, ducts, pipes, tables.
World MakeLab(std::uint64_t seed);
// A basement like MoPATD's: ≈ 850 m², 3.15 m high, four rooms and a corridor joined by doors, 24 columns.
World MakeBasement(std::uint64_t seed);
// A bare 3 × 3 × 3 m room.
World MakeNarrow(std::uint64_t seed);
// A 30 × 20 × 8 m machine hall.
World MakeHall(std::uint64_t seed);

}  // namespace vantage::sim
