// `narrow`: a bare 3 × 3 × 3 m room with a closed door, like the wall-climbing paper's lidar-degraded room: four flat
// walls and nothing else to register against.
#include "sim/worlds/building.hpp"

namespace vantage::sim {

World MakeNarrow(std::uint64_t seed) {
  BuildingBuilder b("narrow", seed, {.height_m = 3.0});
  const int room = b.AddRoom({0.0, 0.0, 3.0, 3.0});
  b.AddDoor(room, Side::kMinX, 1.0, /*open=*/false);
  b.SetStart({1.5, 1.5, 0.0});
  return b.Build();
}

}  // namespace vantage::sim
