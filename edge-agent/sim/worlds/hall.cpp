// `hall`: a spacious 30 × 20 × 8 m machine hall: pilasters and roof beams, a crane runway, machines of stacked
// housings, a large duct and pipes high up, clerestory windows and two closed doors.
#include "sim/worlds/building.hpp"

namespace vantage::sim {

World MakeHall(std::uint64_t seed) {
  const BuildingSettings settings{.height_m = 8.0, .wall_thickness_m = 0.3, .window_sill_m = 4.5, .window_head_m = 6.5};
  BuildingBuilder b("hall", seed, settings);
  const int hall = b.AddRoom({0.0, 0.0, 30.0, 20.0});
  b.SetStart({3.0, 10.0, 0.0});

  b.AddDoor(hall, Side::kMaxX, 2.0, /*open=*/false);
  b.AddDoor(hall, Side::kMinX, 12.0, /*open=*/false);
  for (double offset : {2.5, 9.5, 16.5, 23.5}) b.AddWindow(hall, Side::kMinY, offset, 4.0);
  for (double offset : {3.0, 10.0, 17.0, 24.0}) b.AddRadiator(hall, Side::kMaxY, offset, 2.0);

  // Pilasters along both long walls carry the roof beams and a crane runway on each side.
  for (double x : {7.5, 15.0, 22.5}) {
    b.AddSolid({x - 0.3, 0.0, 0.0}, {x + 0.3, 0.6, 8.0}, SurfaceClass::kColumn, settings.structure_k);
    b.AddSolid({x - 0.3, 19.4, 0.0}, {x + 0.3, 20.0, 8.0}, SurfaceClass::kColumn, settings.structure_k);
    b.AddBeam(hall, Axis::kY, x, 0.4, 0.8);
  }
  b.AddSolid({0.0, 0.6, 6.0}, {30.0, 0.9, 6.4}, SurfaceClass::kBeam, settings.structure_k);
  b.AddSolid({0.0, 19.1, 6.0}, {30.0, 19.4, 6.4}, SurfaceClass::kBeam, settings.structure_k);

  b.AddDuct(hall, Axis::kX, 10.0, 1.2, 6.0, 6.9);
  for (double y : {4.0, 4.4}) b.AddPipe(hall, Axis::kX, y, 6.8, 0.1, 340.0);
  b.AddPipe(hall, Axis::kX, 15.7, 6.7, 0.15, 288.0);

  // Machines: a base housing, a smaller one on top and a stack, each machine warm from its motors.
  constexpr double kMachineK = 305.0;
  for (int i = 0; i < 4; ++i) {
    const PlanRect base = b.Place(hall, 3.0, 2.0, 1.2, 1.5);
    b.AddSolid({base.min_x, base.min_y, 0.0}, {base.max_x, base.max_y, 1.2}, SurfaceClass::kFurniture, kMachineK);
    b.AddSolid({base.min_x + 0.4, base.min_y + 0.3, 1.2}, {base.min_x + 1.9, base.max_y - 0.3, 2.2},
               SurfaceClass::kFurniture, kMachineK);
    b.AddSolid({base.max_x - 0.7, base.min_y + 0.7, 1.2}, {base.max_x - 0.3, base.min_y + 1.1, 3.4},
               SurfaceClass::kFurniture, kMachineK);
  }
  for (int i = 0; i < 3; ++i) {
    const PlanRect crate = b.Place(hall, 1.2, 1.0, 1.0, 1.2);
    b.AddSolid({crate.min_x, crate.min_y, 0.0}, {crate.max_x, crate.max_y, 1.0}, SurfaceClass::kFurniture,
               settings.furniture_k);
  }
  return b.Build();
}

}  // namespace vantage::sim
