#pragma once

// The room outlines and open doors of a generated building (`gen:SEED`), from the generator's plan, so the bench can
// report coverage per room, which rooms the robot entered and which doors it drove through. Bench-only knowledge of
// the generator, as basement_rooms.hpp is for `basement`; the planner is not given it.

#include <string>
#include <vector>

#include <fmt/format.h>

#include "basement_rooms.hpp"
#include "sim/worlds/generated_plan.hpp"

namespace vantage::nbv::bench {

// One outline per rectangle: an L-shaped room's two are "room N" and "room N wing".
inline std::vector<RoomOutline> GeneratedBuildingRooms(const sim::GeneratedPlan& plan) {
  std::vector<RoomOutline> rooms;
  for (std::size_t i = 0; i < plan.rects.size(); ++i) {
    const int room = plan.rect_room[i];
    const sim::PlanRoom& r = plan.rooms[static_cast<std::size_t>(room)];
    const bool wing = r.rects.size() > 1 && r.rects.front() != static_cast<int>(i);
    const sim::PlanRect& p = plan.rects[i];
    rooms.push_back({r.corridor ? std::string("corridor") : fmt::format("room {}{}", room, wing ? " wing" : ""),
                     p.min_x, p.min_y, p.max_x, p.max_y});
  }
  return rooms;
}

// The opening of every open door in plan, wall face to wall face (as BuildingBuilder::AddDoor carves it).
inline std::vector<DoorOutline> GeneratedBuildingOpenDoors(const sim::GeneratedPlan& plan) {
  std::vector<DoorOutline> doors;
  const double t = plan.wall_thickness_m;
  for (const sim::PlanDoor& door : plan.doors) {
    if (!door.open) continue;
    const sim::PlanRect& r = plan.rects[static_cast<std::size_t>(door.rect)];
    const std::string name =
        fmt::format("{:.1f} m, room {} - {}", door.width_m, door.room,
                    door.other_room == 0 ? std::string("corridor") : fmt::format("room {}", door.other_room));
    const double a0 = door.offset_m, a1 = door.offset_m + door.width_m;
    switch (door.side) {
      case sim::Side::kMinX:
        doors.push_back({name, r.min_x - t, r.min_y + a0, r.min_x, r.min_y + a1});
        break;
      case sim::Side::kMaxX:
        doors.push_back({name, r.max_x, r.min_y + a0, r.max_x + t, r.min_y + a1});
        break;
      case sim::Side::kMinY:
        doors.push_back({name, r.min_x + a0, r.min_y - t, r.min_x + a1, r.min_y});
        break;
      case sim::Side::kMaxY:
        doors.push_back({name, r.min_x + a0, r.max_y, r.min_x + a1, r.max_y + t});
        break;
    }
  }
  return doors;
}

}  // namespace vantage::nbv::bench
