#pragma once

#include <cstdint>
#include <vector>

#include "drivers/base.hpp"
#include "sim/worlds/building.hpp"

namespace vantage::sim {

// What the generated buildings (issue 16) are drawn from. A building is a corridor along x with a row of rooms on one
// or both sides; rooms vary in width, depth and height, one may be L-shaped (it wraps behind its neighbour), one
// double-height, one reached only through a neighbour. Then columns, beams, ducts and pipes under the ceilings,
// windows, radiators, furniture and clutter. Lengths in metres.
struct GeneratedBuildingSettings {
  int min_rooms = 3;  // not counting the corridor
  int max_rooms = 10;
  double min_floor_area_m2 = 100.0;  // the rooms' and the corridor's floor, inside the walls
  double max_floor_area_m2 = 500.0;
  double min_room_width_m = 2.8;  // along the corridor, before the area is scaled into range
  double max_room_width_m = 7.5;
  double min_room_depth_m = 3.5;
  double max_room_depth_m = 8.0;
  double min_corridor_width_m = 1.5;
  double max_corridor_width_m = 2.4;
  double min_room_height_m = 2.6;
  double max_room_height_m = 3.6;
  double min_double_height_m = 5.5;
  double max_double_height_m = 7.0;
  double wall_thickness_m = 0.2;
  // Drawn from, evenly; at least one open door has the narrowest (0.8 m is common in housing).
  std::vector<double> door_widths_m = {0.8, 0.9, 1.0, 1.2};
  double two_sided_chance = 0.75;  // rooms on both sides of the corridor (4 rooms or more)
  double l_shaped_chance = 0.5;
  double double_height_chance = 0.4;
  double through_neighbour_chance = 0.35;  // one room has no corridor door, only one from its neighbour
  double neighbour_door_chance = 0.3;      // per pair of neighbouring rooms
  double column_spacing_m = 4.5;           // rooms at least `min_column_room_m` on both sides get a column grid
  double min_column_room_m = 6.0;
};

// A room of the plan: one rectangle, or two touching ones for an L-shaped room.
struct PlanRoom {
  std::vector<int> rects;  // into GeneratedPlan::rects
  double height_m = 3.0;
  bool corridor = false;
  bool double_height = false;
};

// A door in the wall on `side` of rectangle `rect`, `offset_m` from the side's lower end (as BuildingBuilder::AddDoor).
struct PlanDoor {
  int rect = 0;
  Side side = Side::kMinX;
  double offset_m = 0.0;
  double width_m = 1.0;
  bool open = true;
  int room = 0;         // the room of `rect`
  int other_room = -1;  // the room on the other side; -1: outdoors
};

// The floor plan of a generated building, before anything is put in it.
struct GeneratedPlan {
  std::vector<PlanRect> rects;
  std::vector<int> rect_room;  // per rect, its room
  std::vector<PlanRoom> rooms;
  std::vector<PlanDoor> doors;
  drivers::Waypoint start;  // in the corridor, facing along it
  double wall_thickness_m = 0.2;

  double FloorAreaM2() const;
  int RoomCount() const;  // not counting the corridor
  double MaxHeightM() const;
};

// The same plan for the same settings and seed; throws std::invalid_argument for settings out of range.
GeneratedPlan PlanGeneratedBuilding(const GeneratedBuildingSettings& settings, std::uint64_t seed);

}  // namespace vantage::sim
