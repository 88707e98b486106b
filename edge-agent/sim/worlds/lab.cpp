// The `lab`: a campus laboratory like BIMBot's case study (≈ 200 m², 3.5 m high) with columns, beams, ducts and pipes
// under the ceiling, windows with radiators below them, lab tables, chairs and cabinets.
#include "sim/worlds/building.hpp"

namespace vantage::sim {

World MakeLab(std::uint64_t seed) {
  const BuildingSettings settings{.height_m = 3.5};
  BuildingBuilder b("lab", seed, settings);
  const int lab = b.AddRoom({0.0, 0.0, 16.0, 10.5});
  const int store = b.AddRoom({16.2, 0.0, 22.4, 5.0});
  b.SetStart({2.0, 5.25, 0.0});

  b.AddDoor(lab, Side::kMaxX, 1.5, /*open=*/true);   // into the store room
  b.AddDoor(lab, Side::kMinX, 6.5, /*open=*/false);  // the exit, closed
  for (double offset : {2.0, 7.0, 12.0}) {
    b.AddWindow(lab, Side::kMinY, offset, 2.0);
    b.AddRadiator(lab, Side::kMinY, offset + 0.2, 1.6);
  }
  b.AddWindow(store, Side::kMaxX, 1.5, 1.8);

  // Two columns carrying a beam along the room's length and two across it.
  for (double x : {5.33, 10.67}) {
    b.AddColumn(x, 5.25, 0.5);
    b.AddBeam(lab, Axis::kY, x, 0.4, 0.6);
  }
  b.AddBeam(lab, Axis::kX, 5.25, 0.3, 0.5);

  // MEP below the beams: two ducts along the room, pipes across it between the beams and one along the far wall.
  b.AddDuct(lab, Axis::kX, 8.0, 0.8, 2.3, 2.7);
  b.AddDuct(lab, Axis::kX, 2.5, 0.5, 2.45, 2.75);
  b.AddPipe(lab, Axis::kY, 3.0, 2.85, 0.05, 330.0);  // heating flow
  b.AddPipe(lab, Axis::kY, 3.3, 2.86, 0.04, 315.0);  // heating return
  b.AddPipe(lab, Axis::kY, 8.0, 2.82, 0.08, 286.0);  // chilled water
  b.AddPipe(lab, Axis::kY, 13.5, 2.85, 0.05, 293.0);
  b.AddPipe(lab, Axis::kY, 13.8, 2.85, 0.05, 293.0);
  b.AddPipe(lab, Axis::kX, 9.6, 2.6, 0.05, 291.0);
  b.AddDuct(store, Axis::kY, 19.3, 0.4, 2.8, 3.1);
  b.AddPipe(store, Axis::kX, 4.0, 3.0, 0.06, 325.0);

  // Lab tables with chairs on one side (the chairs share the table's placed area).
  for (int i = 0; i < 5; ++i) {
    const PlanRect area = b.Place(lab, 1.6, 1.45, 0.6, 0.9);
    b.AddTable({area.min_x, area.min_y, area.max_x, area.min_y + 0.8}, 0.75);
    for (double x : {area.min_x + 0.4, area.max_x - 0.4}) b.AddChair(x, area.max_y - 0.25, Side::kMaxY);
  }
  for (int i = 0; i < 2; ++i) {
    const PlanRect cabinet = b.Place(lab, 1.0, 0.5, 0.6, 0.9);
    b.AddSolid({cabinet.min_x, cabinet.min_y, 0.0}, {cabinet.max_x, cabinet.max_y, 1.9}, SurfaceClass::kFurniture,
               settings.furniture_k);
  }
  const PlanRect shelf = b.Place(store, 0.6, 1.8, 0.6, 0.9);
  b.AddSolid({shelf.min_x, shelf.min_y, 0.0}, {shelf.max_x, shelf.max_y, 2.0}, SurfaceClass::kFurniture,
             settings.furniture_k);
  return b.Build();
}

}  // namespace vantage::sim
