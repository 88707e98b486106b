#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/mesh_io/mesh_file.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/worlds/generated_building.hpp"
#include "sim/worlds/generated_building_sets.hpp"
#include "sim/worlds/mesh_world.hpp"
#include "support/mesh_areas.hpp"

namespace vantage::sim {
namespace {

using testing::AreaByClass;

struct Generated {
  std::uint64_t seed;
  GeneratedPlan plan;
  World world;
};

// The training buildings, built once for the whole file: building them is most of its time.
class TrainingBuildings : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    buildings_ = std::make_unique<std::vector<Generated>>();
    for (std::uint64_t seed : kGeneratedTrainingSeeds)
      buildings_->push_back({seed, PlanGeneratedBuilding({}, seed), MakeGeneratedBuilding({}, seed)});
  }
  static void TearDownTestSuite() { buildings_.reset(); }
  static const std::vector<Generated>& buildings() { return *buildings_; }

 private:
  static std::unique_ptr<std::vector<Generated>> buildings_;
};
std::unique_ptr<std::vector<Generated>> TrainingBuildings::buildings_;

// Where the base can be whatever way it faces: free floor eroded by the footprint's turning radius.
FloorGrid Turnable(const World& world) {
  const Footprint footprint;
  return world.floor.Eroded(std::hypot(footprint.length_m / 2, footprint.width_m / 2) + footprint.clearance_m);
}

// The free cells of `grid` whose centres lie in the room's rectangles.
std::size_t CellsIn(const FloorGrid& grid, const GeneratedPlan& plan, int room) {
  std::size_t count = 0;
  for (int rect_index : plan.rooms[static_cast<std::size_t>(room)].rects) {
    const PlanRect& rect = plan.rects[static_cast<std::size_t>(rect_index)];
    for (int j = 0; j < grid.height; ++j) {
      const double y = grid.origin_y_m + (j + 0.5) * grid.resolution_m;
      if (y < rect.min_y || y > rect.max_y) continue;
      for (int i = 0; i < grid.width; ++i) {
        const double x = grid.origin_x_m + (i + 0.5) * grid.resolution_m;
        if (x >= rect.min_x && x <= rect.max_x) count += grid.free[static_cast<std::size_t>(j) * grid.width + i];
      }
    }
  }
  return count;
}

// The middle of a door's opening, halfway through the wall, and the direction along the wall.
void DoorCentre(const GeneratedPlan& plan, const PlanDoor& door, double& x, double& y, bool& along_x) {
  const PlanRect& r = plan.rects[static_cast<std::size_t>(door.rect)];
  const double t = plan.wall_thickness_m, half = door.offset_m + door.width_m / 2;
  along_x = door.side == Side::kMinY || door.side == Side::kMaxY;
  x = along_x ? r.min_x + half : door.side == Side::kMinX ? r.min_x - t / 2 : r.max_x + t / 2;
  y = !along_x ? r.min_y + half : door.side == Side::kMinY ? r.min_y - t / 2 : r.max_y + t / 2;
}

TEST(GeneratedBuilding, SameSeedSameBuildingOtherSeedOtherBuilding) {
  const World a = MakeGeneratedBuilding({}, 101), a_again = MakeGeneratedBuilding({}, 101);
  const World b = MakeGeneratedBuilding({}, 102);
  EXPECT_EQ(a.name, "gen:101");
  EXPECT_EQ(a.mesh.vertices, a_again.mesh.vertices);
  EXPECT_EQ(a.mesh.triangles, a_again.mesh.triangles);
  EXPECT_EQ(a.mesh.classes, a_again.mesh.classes);
  EXPECT_EQ(a.thermal.base_k, a_again.thermal.base_k);
  EXPECT_EQ(a.floor.free, a_again.floor.free);
  EXPECT_EQ(a.default_start.x, a_again.default_start.x);
  EXPECT_EQ(a.default_start.y, a_again.default_start.y);
  EXPECT_NE(a.mesh.vertices, b.mesh.vertices);
  // By name, as every tool takes a world: the same building whatever the mission's seed.
  const World named = MakeWorld("gen:101", 7);
  EXPECT_EQ(named.mesh.vertices, a.mesh.vertices);
  EXPECT_EQ(named.seed, 7u);
}

TEST(GeneratedBuilding, NamesAndSettingsAreChecked) {
  EXPECT_EQ(GeneratedWorldSeed("lab"), std::nullopt);
  EXPECT_EQ(GeneratedWorldSeed("gen:18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  for (const char* bad : {"gen:", "gen:12a", "gen:-1", "gen: 1", "gen:18446744073709551616"}) {
    EXPECT_THROW(GeneratedWorldSeed(bad), std::invalid_argument) << bad;
    EXPECT_THROW(MakeWorld(bad, 1), std::invalid_argument) << bad;
  }
  GeneratedBuildingSettings rooms;
  rooms.min_rooms = 5;
  rooms.max_rooms = 4;
  EXPECT_THROW(PlanGeneratedBuilding(rooms, 1), std::invalid_argument);
  GeneratedBuildingSettings door;
  door.door_widths_m = {0.8, std::nan("")};
  EXPECT_THROW(PlanGeneratedBuilding(door, 1), std::invalid_argument);
  GeneratedBuildingSettings no_doors;
  no_doors.door_widths_m.clear();
  EXPECT_THROW(MakeGeneratedBuilding(no_doors, 1), std::invalid_argument);
  GeneratedBuildingSettings area;
  area.max_floor_area_m2 = std::numeric_limits<double>::infinity();
  EXPECT_THROW(PlanGeneratedBuilding(area, 1), std::invalid_argument);
  GeneratedPlan plan = PlanGeneratedBuilding({}, 101);
  plan.rect_room.pop_back();
  EXPECT_THROW(BuildGeneratedBuilding(plan, {}, "broken", 101), std::invalid_argument);
}

TEST_F(TrainingBuildings, RoomCountsAndFloorAreasAreInRange) {
  for (const Generated& g : buildings()) {
    SCOPED_TRACE(g.world.name);
    EXPECT_GE(g.plan.RoomCount(), 3);
    EXPECT_LE(g.plan.RoomCount(), 10);
    EXPECT_GE(g.plan.FloorAreaM2(), 100.0);
    EXPECT_LE(g.plan.FloorAreaM2(), 500.0);
    // The mesh agrees with the plan: its floor is the rooms' floor and the door thresholds, less what stands on it.
    const double floor = AreaByClass(g.world.mesh).at(SurfaceClass::kFloor);
    EXPECT_LE(floor, g.plan.FloorAreaM2() + static_cast<double>(g.plan.doors.size()) * 0.3);
    EXPECT_GE(floor, 0.8 * g.plan.FloorAreaM2());
  }
}

TEST_F(TrainingBuildings, EveryClassTheBenchmarkCountsIsThere) {
  for (const Generated& g : buildings()) {
    SCOPED_TRACE(g.world.name);
    const auto area = AreaByClass(g.world.mesh);
    for (SurfaceClass required : {SurfaceClass::kWall, SurfaceClass::kFloor, SurfaceClass::kCeiling,
                                  SurfaceClass::kDoor, SurfaceClass::kWindow, SurfaceClass::kFurniture}) {
      EXPECT_GT(area.count(required), 0u) << SurfaceClassName(required);
    }
    double mep = 0.0;
    for (const auto& [surface_class, square_m] : area)
      if (GroupOf(surface_class) == ClassGroup::kMep) mep += square_m;
    EXPECT_GT(mep, 5.0);  // at least the corridor's duct and pipes
    ASSERT_EQ(g.world.thermal.base_k.size(), g.world.mesh.triangle_count());
  }
}

TEST_F(TrainingBuildings, EveryRoomIsReachableByTheBase) {
  for (const Generated& g : buildings()) {
    SCOPED_TRACE(g.world.name);
    const FloorGrid turnable = Turnable(g.world);
    const FloorGrid reached = turnable.ReachableFrom(g.world.default_start.x, g.world.default_start.y);
    ASSERT_GT(reached.FreeCount(), 0u);
    for (int room = 0; room < static_cast<int>(g.plan.rooms.size()); ++room) {
      const std::size_t free = CellsIn(turnable, g.plan, room), got = CellsIn(reached, g.plan, room);
      EXPECT_GT(got, 0u) << "room " << room;
      // Furniture never shuts off a part of a room: the base reaches nearly all of where it could stand.
      EXPECT_GE(static_cast<double>(got), 0.99 * static_cast<double>(free)) << "room " << room;
    }
  }
}

// A reached spot inside the room, or none.
std::optional<Eigen::Vector2d> SpotIn(const FloorGrid& reached, const GeneratedPlan& plan, int room) {
  for (int rect_index : plan.rooms[static_cast<std::size_t>(room)].rects) {
    const PlanRect& rect = plan.rects[static_cast<std::size_t>(rect_index)];
    for (double y = rect.min_y + 0.5; y < rect.max_y; y += 0.25) {
      for (double x = rect.min_x + 0.5; x < rect.max_x; x += 0.25)
        if (reached.IsFree(x, y)) return Eigen::Vector2d(x, y);
    }
  }
  return std::nullopt;
}

TEST_F(TrainingBuildings, EveryRoomIsClosedAndItsSurfacesFaceInwards) {
  for (const Generated& g : buildings()) {
    SCOPED_TRACE(g.world.name);
    const RayCaster caster(g.world.mesh);
    const FloorGrid reached = Turnable(g.world).ReachableFrom(g.world.default_start.x, g.world.default_start.y);
    for (int room = 0; room < static_cast<int>(g.plan.rooms.size()); ++room) {
      const std::optional<Eigen::Vector2d> spot = SpotIn(reached, g.plan, room);
      ASSERT_TRUE(spot) << "room " << room;
      // Rays in all directions from eye height: none escapes the building, none meets a surface from behind.
      int escaped = 0, back_faces = 0;
      for (int i = 0; i < 2000; ++i) {
        const double azimuth = i * 2.399963, z = -1.0 + 2.0 * (i + 0.5) / 2000.0;
        const Eigen::Vector3d direction(std::sqrt(1 - z * z) * std::cos(azimuth),
                                        std::sqrt(1 - z * z) * std::sin(azimuth), z);
        const RayHit hit = caster.Cast(Eigen::Vector3d(spot->x(), spot->y(), 1.4), direction, 200.0);
        if (!hit.hit) {
          ++escaped;
        } else {
          const auto& tri = g.world.mesh.triangles[hit.triangle];
          const auto& v = g.world.mesh.vertices;
          back_faces += (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]).dot(direction) > 0;
        }
      }
      EXPECT_EQ(escaped, 0) << "room " << room;
      EXPECT_EQ(back_faces, 0) << "room " << room;
    }
  }
}

TEST_F(TrainingBuildings, OpenDoorsLetTheBaseThroughAndSomeAreNarrow) {
  const Footprint footprint;
  int narrow_doors = 0;
  for (const Generated& g : buildings()) {
    SCOPED_TRACE(g.world.name);
    const FloorGrid reached = Turnable(g.world).ReachableFrom(g.world.default_start.x, g.world.default_start.y);
    for (const PlanDoor& door : g.plan.doors) {
      if (!door.open) continue;
      double x, y;
      bool along_x;
      DoorCentre(g.plan, door, x, y, along_x);
      // The free floor across the opening, measured on the world's floor grid: at least the base plus clearance.
      double free_width = 0.0;
      for (int direction : {-1, 1}) {
        for (double d = 0.0; d < 2.0; d += 0.01) {
          const double px = along_x ? x + direction * d : x, py = along_x ? y : y + direction * d;
          if (!g.world.floor.IsFree(px, py)) break;
          free_width += 0.01;
        }
      }
      EXPECT_GE(free_width, footprint.width_m + 2 * footprint.clearance_m) << door.width_m << " m door";
      EXPECT_NEAR(free_width, door.width_m, 0.03) << door.width_m << " m door";
      // And the base, turned any way, stands in it and is reached from the start.
      EXPECT_TRUE(reached.IsFree(x, y)) << door.width_m << " m door at " << x << ", " << y;
      narrow_doors += door.width_m <= 0.8 + 1e-9;
    }
  }
  EXPECT_GE(narrow_doors, static_cast<int>(kGeneratedTrainingSeeds.size()));
}

TEST_F(TrainingBuildings, TheSetHoldsEveryKindOfRoom) {
  int two_sided = 0, l_shaped = 0, double_height = 0, through_neighbour = 0, with_columns = 0;
  for (const Generated& g : buildings()) {
    SCOPED_TRACE(g.world.name);
    bool north = false, south = false;
    for (std::size_t room = 0; room < g.plan.rooms.size(); ++room) {
      const PlanRoom& r = g.plan.rooms[room];
      if (r.corridor) continue;
      const PlanRect& first = g.plan.rects[static_cast<std::size_t>(r.rects.front())];
      (first.min_y < g.world.default_start.y ? south : north) = true;
      l_shaped += r.rects.size() == 2;
      const bool corridor_door = std::any_of(g.plan.doors.begin(), g.plan.doors.end(), [&](const PlanDoor& d) {
        return d.room == static_cast<int>(room) && d.other_room == 0;
      });
      through_neighbour += !corridor_door;
      if (r.double_height) {
        ++double_height;
        // Looking up from above the furniture, a metre from the walls (columns stand further in): the ceiling, or
        // a beam, duct or pipe under it, higher than any single-height room.
        const RayCaster caster(g.world.mesh);
        const RayHit up =
            caster.Cast(Eigen::Vector3d(first.min_x + 1.0, first.min_y + 1.0, 2.3), Eigen::Vector3d::UnitZ(), 20.0);
        ASSERT_TRUE(up.hit);
        EXPECT_LE(2.3 + up.distance_m, r.height_m + 1e-6);
        EXPECT_GE(2.3 + up.distance_m, r.height_m - 1.3);
        EXPECT_GT(2.3 + up.distance_m, GeneratedBuildingSettings{}.max_room_height_m);
      }
    }
    two_sided += north && south;
    with_columns += AreaByClass(g.world.mesh).count(SurfaceClass::kColumn) > 0;
  }
  EXPECT_GT(two_sided, 0);
  EXPECT_GT(l_shaped, 0);
  EXPECT_GT(double_height, 0);
  EXPECT_GT(through_neighbour, 0);
  EXPECT_GT(with_columns, 0);
}

// The plans alone are cheap: over many seeds (neither training nor held-out ones), every plan is in range, its
// rectangles are apart by a wall or touch (an L-shaped room), and every room is joined to the corridor by open doors.
TEST(GeneratedBuilding, PlansOfManySeedsAreInRangeAndConnected) {
  const GeneratedBuildingSettings settings;
  const Footprint footprint;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    SCOPED_TRACE(seed);
    const GeneratedPlan plan = PlanGeneratedBuilding(settings, seed);
    ASSERT_GE(plan.RoomCount(), settings.min_rooms);
    ASSERT_LE(plan.RoomCount(), settings.max_rooms);
    ASSERT_GE(plan.FloorAreaM2(), settings.min_floor_area_m2);
    ASSERT_LE(plan.FloorAreaM2(), settings.max_floor_area_m2);
    for (std::size_t a = 0; a < plan.rects.size(); ++a) {
      ASSERT_GE(plan.rects[a].max_x - plan.rects[a].min_x, 1.5);
      ASSERT_GE(plan.rects[a].max_y - plan.rects[a].min_y, 1.5);
      for (std::size_t b = a + 1; b < plan.rects.size(); ++b) {
        // Apart by at least a wall, or touching when they are the same room.
        const bool same_room = plan.rect_room[a] == plan.rect_room[b];
        const PlanRect grown = plan.rects[a].Grown(same_room ? 0.0 : plan.wall_thickness_m - 1e-6);
        ASSERT_FALSE(grown.Overlaps(plan.rects[b])) << a << " and " << b;
      }
    }
    std::vector<std::uint8_t> reached(plan.rooms.size(), 0);
    reached[0] = 1;  // the corridor, where the base starts
    for (bool grew = true; grew;) {
      grew = false;
      for (const PlanDoor& door : plan.doors) {
        if (!door.open || door.other_room < 0) continue;
        ASSERT_GE(door.width_m, footprint.width_m + 2 * footprint.clearance_m);
        const auto from = static_cast<std::size_t>(door.room), to = static_cast<std::size_t>(door.other_room);
        if (reached[from] != reached[to]) {
          reached[from] = reached[to] = 1;
          grew = true;
        }
      }
    }
    for (std::size_t room = 0; room < plan.rooms.size(); ++room) ASSERT_TRUE(reached[room]) << "room " << room;
    ASSERT_TRUE(std::any_of(plan.doors.begin(), plan.doors.end(),
                            [](const PlanDoor& d) { return d.open && d.width_m <= 0.8 + 1e-9; }));
  }
}

TEST(GeneratedBuilding, ObjKeepsTheClassesForOtherTools) {
  const World world = MakeGeneratedBuilding({}, 103);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("vantage_gen_103_" + std::to_string(::getpid()) + ".obj")).string();
  WriteObj(path, world.mesh);
  const NamedMesh read = ReadMeshFile(path);
  std::filesystem::remove(path);
  ASSERT_EQ(read.mesh.triangle_count(), world.mesh.triangle_count());
  // Read back as a mesh world, the group names give every class its area back.
  const World loaded = MeshWorld("gen_103.obj", read, MeshClassMap{}, {.floor_resolution_m = 0.1});
  const auto expected = AreaByClass(world.mesh), got = AreaByClass(loaded.mesh);
  ASSERT_EQ(got.size(), expected.size());
  for (const auto& [surface_class, area] : expected) EXPECT_NEAR(got.at(surface_class), area, 1e-6);
}

}  // namespace
}  // namespace vantage::sim
