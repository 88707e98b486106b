#pragma once

// The room outlines of the corridor building the `basement` world is made from, laid out the same way its generator
// lays them out, so the bench can report coverage per room and which rooms the robot entered. sim::World does not
// carry room outlines; this is bench-only knowledge of the generator, not something the planner is given.

#include <string>
#include <vector>

#include <fmt/format.h>

#include "sim/worlds/corridor_building.hpp"

namespace vantage::nbv::bench {

struct RoomOutline {
  std::string name;
  double min_x_m = 0.0, min_y_m = 0.0, max_x_m = 0.0, max_y_m = 0.0;
  // A surface sample belongs to the room when it lies within `margin_m` of the interior, so the room's own wall faces
  // count and the faces of the neighbour across a wall (a wall thickness away) do not.
  bool Contains(double x_m, double y_m, double margin_m) const {
    return x_m >= min_x_m - margin_m && x_m <= max_x_m + margin_m && y_m >= min_y_m - margin_m &&
           y_m <= max_y_m + margin_m;
  }
};

inline std::vector<RoomOutline> CorridorBuildingRooms(const sim::CorridorBuildingSettings& c = {}) {
  const double t = c.wall_thickness_m;
  const double length = c.rooms_per_side * c.room_length_m + (c.rooms_per_side - 1) * t;
  const double corridor_y0 = c.room_depth_m + t, corridor_y1 = corridor_y0 + c.corridor_width_m;
  std::vector<RoomOutline> rooms{{"corridor", 0.0, corridor_y0, length, corridor_y1}};
  for (int side = 0; side < 2; ++side) {
    const double y0 = side == 0 ? 0.0 : corridor_y1 + t;
    for (int i = 0; i < c.rooms_per_side; ++i) {
      const double x0 = i * (c.room_length_m + t);
      rooms.push_back(
          {fmt::format("room {}{}", side == 0 ? 'S' : 'N', i + 1), x0, y0, x0 + c.room_length_m, y0 + c.room_depth_m});
    }
  }
  return rooms;
}

// An open door of the same building, as the generator places it (BuildingBuilder::AddDoor: `offset` from the side's
// lower end, door_width_m wide, through the wall): the rectangle of the opening in plan, wall face to wall face.
struct DoorOutline {
  std::string name;
  double min_x_m = 0.0, min_y_m = 0.0, max_x_m = 0.0, max_y_m = 0.0;
  bool Contains(double x_m, double y_m) const {
    return x_m >= min_x_m && x_m <= max_x_m && y_m >= min_y_m && y_m <= max_y_m;
  }
};

// The open doors: each room's onto the corridor, and the one between the two rooms of the south side (the north
// side's is closed).
inline std::vector<DoorOutline> CorridorBuildingOpenDoors(const sim::CorridorBuildingSettings& c = {},
                                                          double door_width_m = 1.0) {
  const double t = c.wall_thickness_m;
  const double corridor_y0 = c.room_depth_m + t, corridor_y1 = corridor_y0 + c.corridor_width_m;
  std::vector<DoorOutline> doors;
  for (int side = 0; side < 2; ++side) {
    const double y0 = side == 0 ? 0.0 : corridor_y1 + t;
    for (int i = 0; i < c.rooms_per_side; ++i) {
      const double x0 = i * (c.room_length_m + t) + c.room_length_m / 3 - 0.5;
      const double wall_y0 = side == 0 ? c.room_depth_m : corridor_y1;
      doors.push_back({fmt::format("room {}{} - corridor", side == 0 ? 'S' : 'N', i + 1), x0, wall_y0,
                       x0 + door_width_m, wall_y0 + t});
      if (side == 0 && i > 0) {
        const double wall_x0 = i * (c.room_length_m + t) - t, door_y0 = y0 + c.room_depth_m / 2 - 0.5;
        doors.push_back(
            {fmt::format("room S{} - room S{}", i, i + 1), wall_x0, door_y0, wall_x0 + t, door_y0 + door_width_m});
      }
    }
  }
  return doors;
}

}  // namespace vantage::nbv::bench
