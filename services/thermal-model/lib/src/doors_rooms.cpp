#include <algorithm>
#include <cmath>
#include <limits>

#include "vantage/thermal_model/doors.hpp"
#include "vantage/thermal_model/plane_projection.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {

namespace {

// A barrier cell: its centre within this many cells of a wall's foot, enough for the cells of a slanted wall to stay
// 8-connected, so no 4-connected flood leaks through it.
constexpr double kBarrierCells = 0.75;

std::vector<Eigen::Vector2d> FloorRing(const Plane& floor) {
  std::vector<Eigen::Vector2d> ring;
  for (const Eigen::Vector3d& vertex : floor.vertices) ring.push_back(vertex.head<2>());
  return ring;
}

double LowestFloorZ(const std::vector<Plane>& planes) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Plane& plane : planes) {
    if (plane.label != PlaneLabel::kFloor) continue;
    for (const Eigen::Vector3d& vertex : plane.vertices) lowest = std::min(lowest, vertex.z());
  }
  return lowest;
}

// The wall's foot: the horizontal segment its polygon spans, doors included.
std::pair<Eigen::Vector2d, Eigen::Vector2d> WallFoot(const Plane& wall) {
  const PlaneFrame frame = FrameOnPlane(wall.normal, wall.offset_m, wall.centroid);
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const Eigen::Vector2d& uv : ProjectOntoPlane(wall.vertices, frame)) {
    low = std::min(low, uv.x());
    high = std::max(high, uv.x());
  }
  return {LiftFromPlane({low, 0.0}, frame).head<2>(), LiftFromPlane({high, 0.0}, frame).head<2>()};
}

double DistanceToSegment(const Eigen::Vector2d& point, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (point - (a + t * ab)).norm();
}

void MarkFloors(const std::vector<Plane>& planes, RoomMap& map, std::vector<std::uint8_t>& free) {
  for (const Plane& plane : planes) {
    if (plane.label != PlaneLabel::kFloor || plane.vertices.size() < 3) continue;
    const Polygon2 outer{FloorRing(plane), {}};  // furniture's holes in the floor do not split a room
    for (int row = 0; row < map.rows; ++row) {
      for (int column = 0; column < map.columns; ++column) {
        const Eigen::Vector2d centre = map.min_xy + map.cell_m * Eigen::Vector2d(column + 0.5, row + 0.5);
        if (Contains(outer, centre)) free[static_cast<std::size_t>(row * map.columns + column)] = 1;
      }
    }
  }
}

void MarkWalls(const std::vector<Plane>& planes, const DoorSettings& settings, RoomMap& map,
               std::vector<std::uint8_t>& free) {
  const double floor_z = LowestFloorZ(planes);
  for (const Plane& wall : planes) {
    if (wall.label != PlaneLabel::kWall || wall.vertices.size() < 3) continue;
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& vertex : wall.vertices) lowest = std::min(lowest, vertex.z());
    if (lowest - floor_z > settings.wall_foot_height_m) continue;  // a bulkhead, not a partition
    const auto [a, b] = WallFoot(wall);
    for (int row = 0; row < map.rows; ++row) {
      for (int column = 0; column < map.columns; ++column) {
        const Eigen::Vector2d centre = map.min_xy + map.cell_m * Eigen::Vector2d(column + 0.5, row + 0.5);
        if (DistanceToSegment(centre, a, b) <= kBarrierCells * map.cell_m) {
          free[static_cast<std::size_t>(row * map.columns + column)] = 0;
        }
      }
    }
  }
}

// 4-connected flood fill of the free cells; parts below min_room_area_m2 are no room.
void LabelRooms(const std::vector<std::uint8_t>& free, const DoorSettings& settings, RoomMap& map) {
  map.room.assign(free.size(), 0);
  std::vector<std::uint8_t> seen(free.size(), 0);
  std::vector<std::size_t> part;
  const double cell_area = map.cell_m * map.cell_m;
  for (std::size_t seed = 0; seed < free.size(); ++seed) {
    if (free[seed] == 0 || seen[seed] != 0) continue;
    part.assign(1, seed);
    seen[seed] = 1;
    for (std::size_t next = 0; next < part.size(); ++next) {
      const int column = static_cast<int>(part[next] % static_cast<std::size_t>(map.columns));
      const int row = static_cast<int>(part[next] / static_cast<std::size_t>(map.columns));
      for (const auto& [c, r] : {std::pair{column - 1, row}, std::pair{column + 1, row}, std::pair{column, row - 1},
                                 std::pair{column, row + 1}}) {
        if (c < 0 || r < 0 || c >= map.columns || r >= map.rows) continue;
        const std::size_t neighbour = static_cast<std::size_t>(r * map.columns + c);
        if (free[neighbour] == 0 || seen[neighbour] != 0) continue;
        seen[neighbour] = 1;
        part.push_back(neighbour);
      }
    }
    if (static_cast<double>(part.size()) * cell_area < settings.min_room_area_m2) continue;
    ++map.room_count;
    for (std::size_t cell : part) map.room[cell] = map.room_count;
  }
}

// The room at `point`, or, when it falls on a wall's barrier, the first room further along `outwards`.
std::uint32_t RoomOfSide(const RoomMap& rooms, const Eigen::Vector3d& point, const Eigen::Vector3d& outwards) {
  for (int step = 0; step <= 6; ++step) {
    const std::uint32_t room = rooms.At(point + step * rooms.cell_m * outwards);
    if (room != 0) return room;
  }
  return 0;
}

// The two faces of one doorway: facing walls, centres closer than half the door's width.
bool SameDoorway(const Door& a, const Door& b, const std::vector<Plane>& planes) {
  const auto normal = [&](std::uint32_t id) {
    for (const Plane& plane : planes) {
      if (plane.id == id) return plane.normal;
    }
    return Eigen::Vector3d(Eigen::Vector3d::Zero());
  };
  return a.wall_plane_id != b.wall_plane_id && normal(a.wall_plane_id).dot(normal(b.wall_plane_id)) < -0.9 &&
         (a.centre_mission - b.centre_mission).norm() < 0.5 * std::min(a.width_m, b.width_m);
}

}  // namespace

std::uint32_t RoomMap::At(const Eigen::Vector3d& point_mission) const {
  if (columns == 0) return 0;
  const Eigen::Vector2d at = (point_mission.head<2>() - min_xy) / cell_m;
  const int column = static_cast<int>(std::floor(at.x()));
  const int row = static_cast<int>(std::floor(at.y()));
  if (column < 0 || row < 0 || column >= columns || row >= rows) return 0;
  return room[static_cast<std::size_t>(row * columns + column)];
}

RoomMap FindRooms(const std::vector<Plane>& planes, const DoorSettings& settings) {
  RoomMap map;
  map.cell_m = settings.room_cell_m;
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const Plane& plane : planes) {
    if (plane.label != PlaneLabel::kFloor) continue;
    for (const Eigen::Vector3d& vertex : plane.vertices) {
      low = low.cwiseMin(vertex.head<2>());
      high = high.cwiseMax(vertex.head<2>());
    }
  }
  if (!(low.x() <= high.x())) return map;
  map.min_xy = low;
  map.columns = std::max(1, static_cast<int>(std::ceil((high.x() - low.x()) / map.cell_m)));
  map.rows = std::max(1, static_cast<int>(std::ceil((high.y() - low.y()) / map.cell_m)));
  std::vector<std::uint8_t> free(static_cast<std::size_t>(map.columns) * static_cast<std::size_t>(map.rows), 0);
  MarkFloors(planes, map, free);
  MarkWalls(planes, settings, map, free);
  LabelRooms(free, settings, map);
  return map;
}

std::vector<Door> FindDoors(const std::vector<Plane>& planes, const DoorSettings& settings) {
  std::vector<Door> faces;
  for (const Plane& plane : planes) {
    for (const Door& door : FindWallDoors(plane, settings)) faces.push_back(door);
  }
  std::vector<Door> doors;
  std::vector<std::uint8_t> taken(faces.size(), 0);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (taken[i] != 0) continue;
    Door door = faces[i];
    for (std::size_t j = i + 1; j < faces.size(); ++j) {
      if (taken[j] != 0 || !SameDoorway(door, faces[j], planes)) continue;
      taken[j] = 1;
      door.centre_mission = 0.5 * (door.centre_mission + faces[j].centre_mission);
      door.back_mission = faces[j].front_mission;
      door.width_m = std::min(door.width_m, faces[j].width_m);
      door.height_m = std::min(door.height_m, faces[j].height_m);
      break;
    }
    doors.push_back(door);
  }
  const RoomMap rooms = FindRooms(planes, settings);
  for (Door& door : doors) {
    const Eigen::Vector3d outwards = (door.front_mission - door.back_mission).normalized();
    door.front_room = RoomOfSide(rooms, door.front_mission, outwards);
    door.back_room = RoomOfSide(rooms, door.back_mission, -outwards);
  }
  return doors;
}

}  // namespace vantage::thermal_model
