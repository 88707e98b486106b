#include "sim/worlds/world.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/worlds/generated_building.hpp"
#include "sim/worlds/mesh_world.hpp"

namespace vantage::sim {

bool IsFreeInterior(const World& world, double x_m, double y_m) { return world.floor.IsFree(x_m, y_m); }

bool FootprintFree(const World& world, double x_m, double y_m, double yaw_rad, const Footprint& footprint) {
  // Sample the inflated rectangle at the grid's resolution, edges included, so no obstacle cell slips between samples.
  const double half_length = footprint.length_m / 2 + footprint.clearance_m;
  const double half_width = footprint.width_m / 2 + footprint.clearance_m;
  const double step = world.floor.resolution_m / 2;
  const int along = static_cast<int>(std::ceil(2 * half_length / step));
  const int across = static_cast<int>(std::ceil(2 * half_width / step));
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  for (int i = 0; i <= along; ++i) {
    const double u = -half_length + 2 * half_length * i / along;
    for (int j = 0; j <= across; ++j) {
      const double v = -half_width + 2 * half_width * j / across;
      if (!world.floor.IsFree(x_m + c * u - s * v, y_m + s * u + c * v)) return false;
    }
  }
  return true;
}

World MakeWorld(const std::string& name, std::uint64_t seed) {
  if (name == "two_rooms") return MakeTwoRooms(seed);
  if (name == "lab") return MakeLab(seed);
  if (name == "basement") return MakeBasement(seed);
  if (name == "narrow") return MakeNarrow(seed);
  if (name == "hall") return MakeHall(seed);
  if (const std::optional<std::uint64_t> building = GeneratedWorldSeed(name)) {
    // The name is the building, contents included, so a mission's seed varies the mission, not the building.
    World world = MakeGeneratedBuilding(GeneratedBuildingSettings{}, *building);
    world.seed = seed;
    return world;
  }
  if (IsMeshFilePath(name)) {
    World world = LoadMeshWorld(name);
    world.seed = seed;
    return world;
  }
  throw std::invalid_argument("unknown world '" + name +
                              "' (known: two_rooms, lab, basement, narrow, hall, gen:SEED for a generated building, or "
                              "a mesh file: .obj, .ply, .stl, .ifc, .gltf...)");
}

}  // namespace vantage::sim
