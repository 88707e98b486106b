#include "vantage/nbv/rooms.hpp"

#include <algorithm>
#include <map>
#include <queue>
#include <utility>

namespace vantage::nbv {
namespace {

constexpr int kNone = -1;

template <typename Visit>
void ForNeighbours(const Grid2D& grid, const Eigen::Vector2i& cell, Visit&& visit) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Eigen::Vector2i next = cell + Eigen::Vector2i(dx, dy);
      if ((dx != 0 || dy != 0) && grid.Contains(next)) visit(grid.Index(next));
    }
}

// Room cores: 8-connected regions of clear cells; those too small get no label.
std::vector<int> LabelCores(const Grid2D& grid, double min_room_area_m2, std::vector<double>& areas) {
  std::vector<int> label(grid.cell_count(), kNone);
  std::vector<std::uint8_t> seen(grid.cell_count(), 0);
  const double cell_area = grid.cell_m * grid.cell_m;
  for (std::size_t first = 0; first < grid.cell_count(); ++first) {
    if (grid.clear[first] == 0 || seen[first] != 0) continue;
    std::vector<std::size_t> region{first};
    seen[first] = 1;
    for (std::size_t i = 0; i < region.size(); ++i) {
      ForNeighbours(grid, grid.CellOf(region[i]), [&](std::size_t next) {
        if (grid.clear[next] == 0 || seen[next] != 0) return;
        seen[next] = 1;
        region.push_back(next);
      });
    }
    const double area = static_cast<double>(region.size()) * cell_area;
    if (area < min_room_area_m2) continue;
    for (std::size_t cell : region) label[cell] = static_cast<int>(areas.size());
    areas.push_back(area);
  }
  return label;
}

// Grows the labels breadth first into the cells `may_enter` admits, from every labelled cell at once.
template <typename MayEnter>
void Grow(const Grid2D& grid, std::vector<int>& label, MayEnter&& may_enter) {
  std::queue<std::size_t> frontier;
  for (std::size_t cell = 0; cell < label.size(); ++cell)
    if (label[cell] != kNone) frontier.push(cell);
  while (!frontier.empty()) {
    const std::size_t cell = frontier.front();
    frontier.pop();
    ForNeighbours(grid, grid.CellOf(cell), [&](std::size_t next) {
      if (label[next] != kNone || !may_enter(next)) return;
      label[next] = label[cell];
      frontier.push(next);
    });
  }
}

std::vector<Door> FindDoors(const Grid2D& grid, const std::vector<int>& label) {
  // The traversable cells beside a traversable cell of another room, per pair of rooms, in 8-connected clusters.
  std::map<std::pair<int, int>, std::vector<std::size_t>> meeting;
  for (std::size_t cell = 0; cell < label.size(); ++cell) {
    if (grid.traversable[cell] == 0 || label[cell] == kNone) continue;
    ForNeighbours(grid, grid.CellOf(cell), [&](std::size_t next) {
      if (grid.traversable[next] == 0 || label[next] == kNone || label[next] == label[cell]) return;
      const std::pair<int, int> pair = std::minmax(label[cell], label[next]);
      std::vector<std::size_t>& cells = meeting[pair];
      if (cells.empty() || cells.back() != cell) cells.push_back(cell);
    });
  }
  std::vector<Door> doors;
  std::vector<std::uint8_t> in_pair(grid.cell_count(), 0), seen(grid.cell_count(), 0);
  for (const auto& [pair, cells] : meeting) {
    for (std::size_t cell : cells) in_pair[cell] = 1;
    for (std::size_t first : cells) {
      if (seen[first] != 0) continue;
      std::vector<std::size_t> cluster{first};
      seen[first] = 1;
      for (std::size_t i = 0; i < cluster.size(); ++i) {
        ForNeighbours(grid, grid.CellOf(cluster[i]), [&](std::size_t next) {
          if (in_pair[next] == 0 || seen[next] != 0) return;
          seen[next] = 1;
          cluster.push_back(next);
        });
      }
      Door door{pair.first, pair.second, Eigen::Vector2d::Zero(), 0.0};
      Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300), high = -low;
      for (std::size_t cell : cluster) {
        const Eigen::Vector2d centre = grid.CentreOf(grid.CellOf(cell));
        door.centre += centre;
        low = low.cwiseMin(centre);
        high = high.cwiseMax(centre);
      }
      door.centre /= static_cast<double>(cluster.size());
      door.width_m = (high - low).maxCoeff() + grid.cell_m;
      doors.push_back(door);
    }
    for (std::size_t cell : cells) in_pair[cell] = 0;
  }
  return doors;
}

}  // namespace

RoomMap SegmentRooms(const Grid2D& grid, double min_room_area_m2) {
  RoomMap rooms;
  if (grid.clear.size() != grid.cell_count() || grid.traversable.size() != grid.cell_count()) return rooms;
  rooms.label = LabelCores(grid, min_room_area_m2, rooms.area_m2);
  Grow(grid, rooms.label, [&](std::size_t cell) { return grid.states[cell] == CellState::kFree; });
  rooms.doors = FindDoors(grid, rooms.label);
  Grow(grid, rooms.label, [](std::size_t) { return true; });
  return rooms;
}

int RoomAt(const RoomMap& rooms, const Grid2D& grid, const Eigen::Vector2d& xy) {
  const Eigen::Vector2i cell = grid.CellAt(xy);
  if (!grid.Contains(cell) || rooms.label.empty()) return kNone;
  return rooms.label[grid.Index(cell)];
}

}  // namespace vantage::nbv
