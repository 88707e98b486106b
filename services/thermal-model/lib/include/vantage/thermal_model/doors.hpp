#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/thermal_voxel_model.hpp"

namespace vantage::thermal_model {

struct DoorSettings {
  double robot_width_m = 0.365;  // the robot's base
  double clearance_m = 0.10;     // each side: a door is at least robot_width_m + 2 clearance_m wide
  double min_height_m = 1.8;
  double max_width_m = 3.0;         // wider openings are gaps between walls, not doors
  double floor_tolerance_m = 0.10;  // an opening's bottom within this of the wall's foot reaches the floor
  double raster_m = 0.02;           // the wall polygon's raster the openings are found in
  double room_cell_m = 0.10;        // the floor raster rooms are flood-filled in
  double side_distance_m = 0.40;    // a door's sides: this far in front of and behind its centre
  double min_room_area_m2 = 1.0;    // smaller floor parts (the strip between a wall's two faces) are no room
  double wall_foot_height_m = 0.5;  // walls whose lowest point is higher above the floor do not bound rooms

  double MinWidthM() const { return robot_width_m + 2.0 * clearance_m; }
  std::optional<std::string> Validate() const;
};

// An opening of a wall plane (a hole, or a notch of its outline, reaching the floor) the robot fits through.
struct Door {
  std::uint32_t wall_plane_id = 0;
  Eigen::Vector3d centre_mission = Eigen::Vector3d::Zero();  // the opening's centre on the wall plane
  double width_m = 0.0;
  double height_m = 0.0;
  // A point at floor level side_distance_m along the wall's normal (front: the side the wall faces) and against it.
  Eigen::Vector3d front_mission = Eigen::Vector3d::Zero();
  Eigen::Vector3d back_mission = Eigen::Vector3d::Zero();
  // The rooms (RoomMap ids) of front and back; 0 where the side is in no room.
  std::uint32_t front_room = 0;
  std::uint32_t back_room = 0;
};

// Rooms, as far as the planes define them: the floor planes' outer rings rasterised at room_cell_m, every wall's
// foot (its full horizontal extent, doors closed) a barrier, and each 4-connected part of the rest one room, ids 1..n
// in raster order (lowest y, then x). Doors are what joins them.
struct RoomMap {
  Eigen::Vector2d min_xy = Eigen::Vector2d::Zero();
  double cell_m = 0.1;
  int columns = 0;
  int rows = 0;
  std::vector<std::uint32_t> room;  // row-major, 0: no room (wall, outside every floor)
  std::uint32_t room_count = 0;

  std::uint32_t At(const Eigen::Vector3d& point_mission) const;  // 0 outside
};
RoomMap FindRooms(const std::vector<Plane>& planes, const DoorSettings& settings);

// How much of a room's structural area has a temperature (NBTS finishes a room at 90 % or under 1 % gain): its
// floor's and ceiling's voxels above and below its cells, and its walls' voxels on the side facing into it.
struct RoomCoverage {
  std::uint32_t room = 0;
  double area_m2 = 0.0;
  double sensed_m2 = 0.0;
  double Share() const { return area_m2 > 0.0 ? sensed_m2 / area_m2 : 0.0; }
};
// One entry per room, rooms 1..room_count in order.
std::vector<RoomCoverage> RoomCoverages(const std::vector<PlaneThermalMap>& maps, const RoomMap& rooms);

// The openings of one wall plane wide and tall enough (without rooms).
std::vector<Door> FindWallDoors(const Plane& wall, const DoorSettings& settings);
// Every wall's doors with the rooms they join, in the planes' order. A doorway seen from both rooms is a hole in both
// faces of its wall: doors of facing walls closer than half their width are one, centred between the faces, its front
// the first face's front and its back the other's.
std::vector<Door> FindDoors(const std::vector<Plane>& planes, const DoorSettings& settings);

}  // namespace vantage::thermal_model
