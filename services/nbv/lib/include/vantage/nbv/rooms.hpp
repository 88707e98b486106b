#pragma once

#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/down_projection.hpp"

namespace vantage::nbv {

// A passage between two rooms: traversable cells where the labels of the two rooms meet.
struct Door {
  int room_a = -1;
  int room_b = -1;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double width_m = 0.0;  // the extent of the meeting cells across the passage
};

// Rooms and doors from the planner's own down-projected map, by free-space segmentation at constrictions: a room is
// a connected region of the cells where the robot can turn (Grid2D::clear), so any passage where it cannot (every
// door of a robot-sized building, up to about 2 x (robot radius + margin + cell diagonal), 1.1 m by default) splits
// two rooms; regions under `min_room_area_m2` are nooks, not rooms. Every other known free cell, and then every cell,
// takes the label of the room nearest to it through free space (breadth first), so surfaces along the walls belong to
// the room in front of them. Doors are where two rooms' labels meet in traversable cells.
struct RoomMap {
  std::vector<int> label;       // per grid cell: room index, -1 for none
  std::vector<double> area_m2;  // per room: its clear area
  std::vector<Door> doors;
  int room_count() const { return static_cast<int>(area_m2.size()); }
};

RoomMap SegmentRooms(const Grid2D& grid, double min_room_area_m2);

// The room at a point: its cell's label, -1 outside the grid or where no room reaches.
int RoomAt(const RoomMap& rooms, const Grid2D& grid, const Eigen::Vector2d& xy);

}  // namespace vantage::nbv
