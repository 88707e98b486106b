#include "sim/worlds/corridor_building.hpp"

#include "sim/worlds/building.hpp"

namespace vantage::sim {

World MakeCorridorBuilding(const std::string& name, const CorridorBuildingSettings& c, std::uint64_t seed) {
  // Basement windows: small, high in the outer wall, above the ground outside.
  const BuildingSettings settings{.height_m = c.height_m,
                                  .wall_thickness_m = c.wall_thickness_m,
                                  .window_sill_m = c.height_m - 0.9,
                                  .window_head_m = c.height_m - 0.3};
  BuildingBuilder b(name, seed, settings);
  const double t = c.wall_thickness_m, length = c.rooms_per_side * c.room_length_m + (c.rooms_per_side - 1) * t;
  const double corridor_y0 = c.room_depth_m + t, corridor_y1 = corridor_y0 + c.corridor_width_m;
  const int corridor = b.AddRoom({0.0, corridor_y0, length, corridor_y1});
  b.SetStart({2.0, (corridor_y0 + corridor_y1) / 2, 0.0});
  b.AddDuct(corridor, Axis::kX, corridor_y0 + 0.8, 0.6, c.height_m - 0.55, c.height_m - 0.15);
  b.AddPipe(corridor, Axis::kX, corridor_y1 - 0.4, c.height_m - 0.25, 0.06, 330.0);
  b.AddPipe(corridor, Axis::kX, corridor_y1 - 0.7, c.height_m - 0.25, 0.05, 288.0);

  for (int side = 0; side < 2; ++side) {
    const double y0 = side == 0 ? 0.0 : corridor_y1 + t;
    int previous = -1;
    for (int i = 0; i < c.rooms_per_side; ++i) {
      const double x0 = i * (c.room_length_m + t);
      const int room = b.AddRoom({x0, y0, x0 + c.room_length_m, y0 + c.room_depth_m});
      b.AddDoor(room, side == 0 ? Side::kMaxY : Side::kMinY, c.room_length_m / 3 - 0.5, /*open=*/true);
      if (previous >= 0) b.AddDoor(previous, Side::kMaxX, c.room_depth_m / 2 - 0.5, /*open=*/side == 0);
      previous = room;
      const Side outer = side == 0 ? Side::kMinY : Side::kMaxY;
      for (double offset : {c.room_length_m / 4 - 0.75, 3 * c.room_length_m / 4 - 0.75})
        b.AddWindow(room, outer, offset, 1.5);
      b.AddRadiator(room, outer, c.room_length_m / 2 - 0.75, 1.5);
      for (int j = 0; j < c.columns_across; ++j) {
        const double y = y0 + c.room_depth_m * (j + 0.5) / c.columns_across;
        for (int k = 0; k < c.columns_along; ++k) {
          b.AddColumn(x0 + c.room_length_m * (k + 0.5) / c.columns_along, y, c.column_side_m);
        }
        b.AddBeam(room, Axis::kX, y, 0.35, c.beam_depth_m);
      }
    }
  }
  // Furniture last, so it avoids every door approach and column.
  for (int room = 1; room <= 2 * c.rooms_per_side; ++room) {
    for (int i = 0; i < c.shelves_per_room; ++i) {
      const bool along_x = b.Uniform(0, 1) < 0.5;
      const PlanRect shelf = b.Place(room, along_x ? 2.0 : 0.6, along_x ? 0.6 : 2.0, 0.6, 0.9);
      b.AddSolid({shelf.min_x, shelf.min_y, 0.0}, {shelf.max_x, shelf.max_y, 2.0}, SurfaceClass::kFurniture,
                 settings.furniture_k);
    }
    for (int i = 0; i < c.crates_per_room; ++i) {
      const PlanRect crate = b.Place(room, 1.2, 1.0, 0.6, 0.9);
      b.AddSolid({crate.min_x, crate.min_y, 0.0}, {crate.max_x, crate.max_y, 1.0}, SurfaceClass::kFurniture,
                 settings.furniture_k);
    }
  }
  return b.Build();
}

}  // namespace vantage::sim
