#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

#include "sim/worlds/world.hpp"

namespace vantage::sim {
namespace {

// Dimensions of the built-in world, in metres.
struct TwoRoomsLayout {
  double room_length = 7.0;  // along x
  double room_width = 5.0;   // along y
  double height = 3.0;
  double wall_thickness = 0.2;
  double door_width = 1.0;
  double door_height = 2.1;
  double column_side = 0.4;
};

struct Rect {
  double min_x, min_y, max_x, max_y;
  bool Overlaps(const Rect& other, double margin) const {
    return min_x - margin < other.max_x && other.min_x - margin < max_x && min_y - margin < other.max_y &&
           other.min_y - margin < max_y;
  }
};

using V = Eigen::Vector3d;

// The wall of a room at x = `x`, seen from inside, with a door opening in y ∈ [door_min, door_max], z < door_height.
// `facing` is +1 when the exposed side looks towards +x.
void AddWallWithDoor(TriangleMesh& mesh, double x, int facing, double y_max, double door_min, double door_max,
                     double door_height, double height) {
  auto wall = [&](double y0, double y1, double z0, double z1) {
    const V dy(0, y1 - y0, 0), dz(0, 0, z1 - z0);
    if (facing > 0) {
      AddQuad(mesh, V(x, y0, z0), dy, dz, SurfaceClass::kWall);
    } else {
      AddQuad(mesh, V(x, y1, z0), -dy, dz, SurfaceClass::kWall);
    }
  };
  wall(0, door_min, 0, height);
  wall(door_max, y_max, 0, height);
  wall(door_min, door_max, door_height, height);
}

// A horizontal rectangle at height z minus axis-aligned holes (what stands on it or meets it), split along the
// holes' edges into quads, facing up or down.
void AddHorizontalWithHoles(TriangleMesh& mesh, const Rect& area, double z, bool facing_up,
                            const std::vector<Rect>& holes, SurfaceClass surface_class) {
  std::vector<double> xs = {area.min_x, area.max_x}, ys = {area.min_y, area.max_y};
  for (const Rect& hole : holes) {
    xs.insert(xs.end(),
              {std::clamp(hole.min_x, area.min_x, area.max_x), std::clamp(hole.max_x, area.min_x, area.max_x)});
    ys.insert(ys.end(),
              {std::clamp(hole.min_y, area.min_y, area.max_y), std::clamp(hole.max_y, area.min_y, area.max_y)});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const double cx = (xs[i] + xs[i + 1]) / 2, cy = (ys[j] + ys[j + 1]) / 2;
      bool covered = false;
      for (const Rect& hole : holes) {
        covered = covered || (cx > hole.min_x && cx < hole.max_x && cy > hole.min_y && cy < hole.max_y);
      }
      if (covered) continue;
      const V dx(xs[i + 1] - xs[i], 0, 0), dy(0, ys[j + 1] - ys[j], 0);
      if (facing_up) {
        AddQuad(mesh, V(xs[i], ys[j], z), dx, dy, surface_class);
      } else {
        AddQuad(mesh, V(xs[i], ys[j], z), dy, dx, surface_class);
      }
    }
  }
}

// Floor, ceiling and the three walls without a door of a room spanning [x0, x1] × [0, width]; `door_side_x` is the
// x of the wall that has the door, which the caller adds.
void AddRoom(TriangleMesh& mesh, double x0, double x1, double width, double height, double door_side_x,
             const std::vector<Rect>& on_floor, const std::vector<Rect>& at_ceiling) {
  const double length = x1 - x0;
  AddHorizontalWithHoles(mesh, {x0, 0, x1, width}, 0.0, true, on_floor, SurfaceClass::kFloor);
  AddHorizontalWithHoles(mesh, {x0, 0, x1, width}, height, false, at_ceiling, SurfaceClass::kCeiling);
  AddQuad(mesh, V(x1, 0, 0), V(-length, 0, 0), V(0, 0, height), SurfaceClass::kWall);     // y = 0, faces +y
  AddQuad(mesh, V(x0, width, 0), V(length, 0, 0), V(0, 0, height), SurfaceClass::kWall);  // y = width, faces -y
  if (door_side_x != x0) AddQuad(mesh, V(x0, 0, 0), V(0, width, 0), V(0, 0, height), SurfaceClass::kWall);
  if (door_side_x != x1) AddQuad(mesh, V(x1, width, 0), V(0, -width, 0), V(0, 0, height), SurfaceClass::kWall);
}

}  // namespace

World MakeTwoRooms(std::uint64_t seed) {
  const TwoRoomsLayout layout;
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };

  World world;
  world.name = "two_rooms";
  world.seed = seed;
  TriangleMesh& mesh = world.mesh;

  const double a0 = 0.0, a1 = layout.room_length;
  const double b0 = a1 + layout.wall_thickness, b1 = b0 + layout.room_length;
  const double width = layout.room_width, height = layout.height;
  const double door_min = uniform(1.0, width - 1.0 - layout.door_width);
  const double door_max = door_min + layout.door_width;

  AddWallWithDoor(mesh, a1, -1, width, door_min, door_max, layout.door_height, height);
  AddWallWithDoor(mesh, b0, +1, width, door_min, door_max, layout.door_height, height);
  // The door opening through the dividing wall: its floor, the lintel's underside and the two jambs.
  const double t = layout.wall_thickness;
  AddQuad(mesh, V(a1, door_min, 0), V(t, 0, 0), V(0, layout.door_width, 0), SurfaceClass::kFloor);
  AddQuad(mesh, V(a1, door_min, layout.door_height), V(0, layout.door_width, 0), V(t, 0, 0), SurfaceClass::kDoor);
  AddQuad(mesh, V(a1, door_min, 0), V(0, 0, layout.door_height), V(t, 0, 0), SurfaceClass::kDoor);
  AddQuad(mesh, V(a1, door_max, 0), V(t, 0, 0), V(0, 0, layout.door_height), SurfaceClass::kDoor);

  world.floor = FloorGrid::Blocked(a0 - 0.5, -0.5, b1 + 0.5, width + 0.5, 0.02);
  world.floor.Mark(a0, 0, a1, width, true);
  world.floor.Mark(b0, 0, b1, width, true);
  world.floor.Mark(a1 - 0.01, door_min, b0 + 0.01, door_max, true);

  world.default_start = {1.5, width / 2, 0.0};
  // Keep the start, the door's approaches, a strip along the walls and gaps between objects clear (wider than the
  // base's diagonal), so the base can always get around.
  std::vector<Rect> placed = {{world.default_start.x - 0.5, world.default_start.y - 0.5, world.default_start.x + 0.5,
                               world.default_start.y + 0.5},
                              {a1 - 1.0, door_min - 0.2, b0 + 1.0, door_max + 0.2}};
  auto place = [&](double x_lo, double x_hi, double size_x, double size_y) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const double x = uniform(x_lo + 0.6, x_hi - 0.6 - size_x);
      const double y = uniform(0.6, width - 0.6 - size_y);
      const Rect candidate{x, y, x + size_x, y + size_y};
      bool clear = true;
      for (const Rect& other : placed) clear = clear && !candidate.Overlaps(other, 0.7);
      if (clear) {
        placed.push_back(candidate);
        return candidate;
      }
    }
    throw std::logic_error("two_rooms: no room left to place an object");
  };

  const Rect column = place(a0, a1, layout.column_side, layout.column_side);
  AddBox(mesh, V(column.min_x, column.min_y, 0), V(column.max_x, column.max_y, height), SurfaceClass::kColumn, false,
         false);
  struct Furniture {
    bool in_room_a;
    double size_x, size_y, size_z;
  };
  const Furniture furniture[] = {{true, 1.2, 0.8, 0.75}, {false, 1.6, 0.8, 0.75}, {false, 0.5, 1.0, 1.8}};
  std::vector<Rect> room_a_floor_holes = {column}, room_b_floor_holes;
  for (const Furniture& item : furniture) {
    const Rect box = item.in_room_a ? place(a0, a1, item.size_x, item.size_y) : place(b0, b1, item.size_x, item.size_y);
    AddBox(mesh, V(box.min_x, box.min_y, 0), V(box.max_x, box.max_y, item.size_z), SurfaceClass::kFurniture, true,
           false);
    world.floor.Mark(box.min_x, box.min_y, box.max_x, box.max_y, false);
    (item.in_room_a ? room_a_floor_holes : room_b_floor_holes).push_back(box);
  }
  world.floor.Mark(column.min_x, column.min_y, column.max_x, column.max_y, false);

  AddRoom(mesh, a0, a1, width, height, a1, room_a_floor_holes, {column});
  AddRoom(mesh, b0, b1, width, height, b0, room_b_floor_holes, {});
  world.thermal = UniformThermalField(mesh, 293.15);
  return world;
}

}  // namespace vantage::sim
