// vantage-world-obj: writes a world's ground-truth mesh as OBJ, one group per surface class (wall, floor, ceiling,
// column, beam, door, window, duct, pipe, furniture), so a generated building can be opened in other tools and read
// back as a mesh world with its classes; for a generated building it also lists its rooms and doors.
// Example: vantage-world-obj --world=gen:101 --out=gen_101.obj
#include <cstdio>
#include <exception>

#include "sim/mesh_io/mesh_file.hpp"
#include "sim/worlds/generated_building.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/rpc/flags.hpp"

namespace {

void PrintPlan(const vantage::sim::GeneratedPlan& plan) {
  std::printf("%d rooms and a corridor, %.1f m2 of floor, up to %.2f m high\n", plan.RoomCount(), plan.FloorAreaM2(),
              plan.MaxHeightM());
  for (std::size_t room = 0; room < plan.rooms.size(); ++room) {
    const vantage::sim::PlanRoom& r = plan.rooms[room];
    std::printf("  room %zu%s%s%s, %.2f m high:", room, r.corridor ? " (corridor)" : "",
                r.rects.size() > 1 ? " (L-shaped)" : "", r.double_height ? " (double height)" : "", r.height_m);
    for (int rect : r.rects) {
      const vantage::sim::PlanRect& p = plan.rects[static_cast<std::size_t>(rect)];
      std::printf(" [%.2f, %.2f] x [%.2f, %.2f]", p.min_x, p.max_x, p.min_y, p.max_y);
    }
    std::printf("\n");
  }
  for (const vantage::sim::PlanDoor& door : plan.doors) {
    static const char* const kSides[] = {"-x", "+x", "-y", "+y"};
    std::printf("  door %.2f m %s: room %d to %s, in side %s of rectangle %d at %.2f m\n", door.width_m,
                door.open ? "open" : "closed", door.room,
                door.other_room < 0 ? "outside" : std::to_string(door.other_room).c_str(),
                kSides[static_cast<int>(door.side)], door.rect, door.offset_m);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const vantage::Flags flags(argc, argv, "vantage-world-obj: write a sim world's mesh as OBJ with its classes",
                             {{"world", "gen:101", "world name (built-in, gen:SEED or a mesh file)", ""},
                              {"seed", "1", "world seed", ""},
                              {"out", "", "OBJ file to write", ""}});
  if (flags.Get("out").empty()) {
    std::fprintf(stderr, "vantage-world-obj: --out is required\n");
    return 2;
  }
  try {
    const vantage::sim::World world = vantage::sim::MakeWorld(flags.Get("world"), flags.GetInt("seed"));
    vantage::sim::WriteObj(flags.Get("out"), world.mesh);
    std::printf("%s: %zu triangles written to %s; start (%.2f, %.2f)\n", world.name.c_str(),
                world.mesh.triangle_count(), flags.Get("out").c_str(), world.default_start.x, world.default_start.y);
    if (const std::optional<std::uint64_t> seed = vantage::sim::GeneratedWorldSeed(flags.Get("world"))) {
      PrintPlan(vantage::sim::PlanGeneratedBuilding({}, *seed));
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "vantage-world-obj: %s\n", error.what());
    return 1;
  }
  return 0;
}
