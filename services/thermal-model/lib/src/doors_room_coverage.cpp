#include "vantage/thermal_model/doors.hpp"

namespace vantage::thermal_model {

namespace {

// A wall voxel's room: the first room along the wall's normal within a few room cells (its foot is a barrier).
std::uint32_t RoomInFront(const RoomMap& rooms, const Eigen::Vector3d& centre, const Eigen::Vector3d& normal) {
  Eigen::Vector3d horizontal(normal.x(), normal.y(), 0.0);
  if (horizontal.norm() < 1e-6) return 0;
  horizontal.normalize();
  for (int step = 1; step <= 6; ++step) {
    const std::uint32_t room = rooms.At(centre + step * rooms.cell_m * horizontal);
    if (room != 0) return room;
  }
  return 0;
}

// A floor or ceiling voxel's room: the room under it, or, on a wall's foot (barrier cells are no room), the nearest
// room a few cells to one side.
std::uint32_t RoomAtOrBeside(const RoomMap& rooms, const Eigen::Vector3d& centre) {
  if (const std::uint32_t room = rooms.At(centre); room != 0) return room;
  for (int step = 1; step <= 3; ++step) {
    const double offset = step * rooms.cell_m;
    for (const Eigen::Vector3d& direction :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)}) {
      if (const std::uint32_t room = rooms.At(centre + offset * direction); room != 0) return room;
    }
  }
  return 0;
}

}  // namespace

std::vector<RoomCoverage> RoomCoverages(const std::vector<PlaneThermalMap>& maps, const RoomMap& rooms) {
  std::vector<RoomCoverage> coverages(rooms.room_count);
  for (std::uint32_t room = 0; room < rooms.room_count; ++room) coverages[room].room = room + 1;
  for (const PlaneThermalMap& map : maps) {
    if (!IsStructural(map.label)) continue;
    const double cell_area = map.cell_m * map.cell_m;
    for (int row = 0; row < map.rows; ++row) {
      for (int column = 0; column < map.columns; ++column) {
        const std::size_t index = map.Index(column, row);
        if (map.inside[index] == 0) continue;
        const Eigen::Vector3d centre = map.CellCentreMission(column, row);
        const std::uint32_t room = map.label == PlaneLabel::kWall ? RoomInFront(rooms, centre, map.frame.normal)
                                                                  : RoomAtOrBeside(rooms, centre);
        if (room == 0) continue;
        coverages[room - 1].area_m2 += cell_area;
        if (map.Sensed(index)) coverages[room - 1].sensed_m2 += cell_area;
      }
    }
  }
  return coverages;
}

}  // namespace vantage::thermal_model
