#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "sim/sensors/ray_caster.hpp"
#include "sim/worlds/box_model.hpp"
#include "sim/worlds/building.hpp"
#include "sim/worlds/world.hpp"
#include "support/mesh_areas.hpp"

namespace vantage::sim {
namespace {

using V = Eigen::Vector3d;

using testing::AreaByClass;

V Normal(const TriangleMesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  return (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
      .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
      .normalized();
}

// Rays in all directions from a point: how many escape, and how many hit a triangle from behind.
struct RayCheck {
  int escaped = 0;
  int back_faces = 0;
};
RayCheck CastAround(const TriangleMesh& mesh, const V& origin) {
  const RayCaster caster(mesh);
  RayCheck check;
  for (int i = 0; i < 3000; ++i) {
    const double azimuth = i * 2.399963, z = -1.0 + 2.0 * (i + 0.5) / 3000.0;
    const V direction(std::sqrt(1 - z * z) * std::cos(azimuth), std::sqrt(1 - z * z) * std::sin(azimuth), z);
    const RayHit hit = caster.Cast(origin, direction, 200.0);
    if (!hit.hit) {
      ++check.escaped;
    } else if (Normal(mesh, hit.triangle).dot(direction) > 0) {
      ++check.back_faces;
    }
  }
  return check;
}

TEST(BoxModel, RoomCarvedFromMassExposesItsSixFacesInwards) {
  const std::vector<BoxStep> steps = {{V(-1, -1, -1), V(5, 4, 3.5), true, SurfaceClass::kWall, 290.0},
                                      {V(0, 0, 0), V(4, 3, 2.5), false}};
  const BoxModelSurface surface = MeshBoxModel(steps);
  EXPECT_EQ(surface.mesh.triangle_count(), 12u);  // merged: two triangles per face
  EXPECT_NEAR(TotalArea(surface.mesh), 2 * 12.0 + 2 * 2.5 * 7.0, 1e-9);
  for (std::size_t t = 0; t < surface.mesh.triangle_count(); ++t) {
    const auto& tri = surface.mesh.triangles[t];
    const V centroid =
        (surface.mesh.vertices[tri[0]] + surface.mesh.vertices[tri[1]] + surface.mesh.vertices[tri[2]]) / 3;
    EXPECT_LT(Normal(surface.mesh, t).dot(centroid - V(2, 1.5, 1.25)), 0.0);  // faces the room's centre
    EXPECT_EQ(surface.triangle_step[t], 0u);
  }
  const RayCheck check = CastAround(surface.mesh, V(1, 1, 1));
  EXPECT_EQ(check.escaped, 0);
  EXPECT_EQ(check.back_faces, 0);
}

TEST(BoxModel, ObjectsHideWhatTheyTouch) {
  // A table (top and one leg) on the floor of a room: the leg's foot and the floor under it are not exposed, the
  // table top's underside is.
  const std::vector<BoxStep> steps = {{V(-1, -1, -1), V(5, 4, 3.5), true, SurfaceClass::kWall},
                                      {V(0, 0, 0), V(4, 3, 2.5), false},
                                      {V(1, 1, 0.7), V(2, 2, 0.75), true, SurfaceClass::kFurniture},
                                      {V(1, 1, 0), V(1.1, 1.1, 0.7), true, SurfaceClass::kFurniture}};
  const auto area = AreaByClass(MeshBoxModel(steps).mesh);
  const double top = 2 * 1.0 + 4 * 0.05 - 0.01, leg = 4 * 0.1 * 0.7;
  EXPECT_NEAR(area.at(SurfaceClass::kFurniture), top + leg, 1e-9);
  EXPECT_NEAR(area.at(SurfaceClass::kWall), 2 * 12.0 + 2 * 2.5 * 7.0 - 0.01, 1e-9);
  const FloorGrid floor = FloorOfBoxModel(steps, 0.02, 1.8);
  EXPECT_TRUE(floor.IsFree(3.0, 2.5));
  EXPECT_FALSE(floor.IsFree(1.5, 1.5));  // under the table top: the mast would hit it
  EXPECT_FALSE(floor.IsFree(-0.5, 1.5));
}

TEST(FloorGrid, ErosionAndFloodFill) {
  FloorGrid grid = FloorGrid::Blocked(0, 0, 4, 2, 0.1);
  grid.Mark(0.1, 0.1, 1.9, 1.9, true);
  grid.Mark(2.1, 0.1, 3.9, 1.9, true);
  grid.Mark(1.85, 0.8, 2.15, 1.2, true);  // a 0.4 m gap between the two halves
  EXPECT_EQ(grid.ReachableFrom(0.5, 0.5).IsFree(3.5, 1.5), true);
  const FloorGrid eroded = grid.Eroded(0.15);
  EXPECT_TRUE(eroded.IsFree(1.0, 1.0));
  EXPECT_FALSE(eroded.IsFree(0.15, 1.0));                                    // too close to the edge
  EXPECT_TRUE(eroded.ReachableFrom(0.5, 0.5).IsFree(3.5, 1.5));              // a 0.3 m body passes the 0.4 m gap
  EXPECT_FALSE(grid.Eroded(0.21).ReachableFrom(0.5, 0.5).IsFree(3.5, 1.5));  // a 0.42 m one does not
  EXPECT_EQ(grid.ReachableFrom(-1, -1).FreeCount(), 0u);
}

struct WorldCase {
  const char* name;
  double floor_area_m2;  // the rooms' area, before furniture
  double height_m;
  std::vector<V> room_points;  // a free spot in every room, to be reached from the start
};

class BuiltInWorld : public ::testing::TestWithParam<WorldCase> {};

TEST_P(BuiltInWorld, HasItsSizeClassesAndAClosedInwardSurface) {
  const WorldCase& c = GetParam();
  const World world = MakeWorld(c.name, 1);
  const auto area = AreaByClass(world.mesh);
  // The rooms' floor and door thresholds, less what stands on the floor.
  EXPECT_LE(area.at(SurfaceClass::kFloor), c.floor_area_m2 * 1.01);
  EXPECT_GE(area.at(SurfaceClass::kFloor), c.floor_area_m2 * 0.85);
  double max_z = 0;
  for (const V& v : world.mesh.vertices) max_z = std::max(max_z, v.z());
  EXPECT_NEAR(max_z, c.height_m, 1e-9);
  for (SurfaceClass required :
       {SurfaceClass::kWall, SurfaceClass::kFloor, SurfaceClass::kCeiling, SurfaceClass::kDoor}) {
    EXPECT_GT(area.count(required), 0u) << SurfaceClassName(required);
  }
  ASSERT_EQ(world.thermal.base_k.size(), world.mesh.triangle_count());
  const V eye(world.default_start.x, world.default_start.y, 1.4);
  const RayCheck check = CastAround(world.mesh, eye);
  EXPECT_EQ(check.escaped, 0);
  EXPECT_EQ(check.back_faces, 0);
  // Every room is reachable by the base: erode the free floor by its half width plus clearance and flood fill.
  const Footprint footprint;
  const FloorGrid reachable = world.floor.Eroded(footprint.width_m / 2 + footprint.clearance_m)
                                  .ReachableFrom(world.default_start.x, world.default_start.y);
  for (const V& point : c.room_points) EXPECT_TRUE(reachable.IsFree(point.x(), point.y())) << point.transpose();
}

INSTANTIATE_TEST_SUITE_P(
    Worlds, BuiltInWorld,
    ::testing::Values(WorldCase{"lab", 168.0 + 31.0 + 0.2 + 0.16, 3.5, {V(14.8, 9.5, 0), V(21.8, 4.5, 0)}},
                      WorldCase{"basement",
                                4 * 182.0 + 40.2 * 3.0 + 5 * 0.2 + 0.16,
                                3.15,
                                {V(1.0, 0.5, 0), V(39.5, 0.5, 0), V(1.0, 21.0, 0), V(39.5, 21.0, 0), V(39.5, 10.8, 0)}},
                      WorldCase{"narrow", 9.0 + 0.16, 3.0, {V(2.5, 2.5, 0)}},
                      WorldCase{"hall", 600.0 + 2 * 0.26, 8.0, {V(29.0, 19.0, 0), V(29.0, 1.0, 0)}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(BuiltInWorlds, SpecialFeaturesAreThere) {
  const World lab = MakeWorld("lab", 1);
  const auto lab_area = AreaByClass(lab.mesh);
  for (SurfaceClass c : {SurfaceClass::kColumn, SurfaceClass::kBeam, SurfaceClass::kWindow, SurfaceClass::kDuct,
                         SurfaceClass::kPipe, SurfaceClass::kFurniture}) {
    EXPECT_GT(lab_area.count(c), 0u) << SurfaceClassName(c);
  }
  // 24 columns of 0.5 m × 3.15 m, their four sides exposed less where a beam runs into them.
  const auto basement_area = AreaByClass(MakeWorld("basement", 1).mesh);
  EXPECT_LE(basement_area.at(SurfaceClass::kColumn), 24 * 4 * 0.5 * 3.15 + 1e-9);
  EXPECT_GE(basement_area.at(SurfaceClass::kColumn), 24 * (4 * 0.5 * 3.15 - 2 * 0.35 * 0.45) - 1e-9);
  EXPECT_EQ(AreaByClass(MakeWorld("narrow", 1).mesh).count(SurfaceClass::kFurniture), 0u);
}

TEST(BuiltInWorlds, SeedMovesFurnitureOnly) {
  const World a = MakeWorld("lab", 1), a_again = MakeWorld("lab", 1), b = MakeWorld("lab", 2);
  EXPECT_EQ(a.mesh.vertices, a_again.mesh.vertices);
  EXPECT_EQ(a.mesh.classes, a_again.mesh.classes);
  EXPECT_EQ(a.floor.free, a_again.floor.free);
  EXPECT_NE(a.mesh.vertices, b.mesh.vertices);
  const auto area_a = AreaByClass(a.mesh), area_b = AreaByClass(b.mesh);
  for (SurfaceClass c : {SurfaceClass::kWall, SurfaceClass::kColumn, SurfaceClass::kWindow, SurfaceClass::kPipe}) {
    EXPECT_NEAR(area_a.at(c), area_b.at(c), 1e-6) << SurfaceClassName(c);
  }
  EXPECT_THROW(MakeWorld("castle", 1), std::invalid_argument);
}

TEST(ThermalField, WindowsColdRadiatorsHotJointsColder) {
  const World lab = MakeWorld("lab", 1);
  double window = 0, radiator = 0;
  for (std::size_t t = 0; t < lab.mesh.triangle_count(); ++t) {
    if (lab.mesh.classes[t] == SurfaceClass::kWindow) window = lab.thermal.base_k[t];
    radiator = std::max(radiator, static_cast<double>(lab.thermal.base_k[t]));
  }
  EXPECT_LT(window, 285.0);
  EXPECT_GT(radiator, 315.0);
  // On the exterior wall at y = 0 (windows at x ∈ [2, 4], [7, 9], [12, 14] above radiators): colder at the ceiling
  // joint than at mid-height between two windows, warmer just above a radiator.
  const RayCaster caster(lab.mesh);
  auto wall_temperature = [&](double x, double z) {
    const V origin(x, 1.0, z);
    const RayHit hit = caster.Cast(origin, V(0, -1, 0), 5.0);
    EXPECT_TRUE(hit.hit);
    EXPECT_EQ(lab.mesh.classes[hit.triangle], SurfaceClass::kWall);
    return lab.thermal.TemperatureK(lab.mesh, hit.triangle, origin + V(0, -hit.distance_m, 0));
  };
  EXPECT_LT(wall_temperature(6.0, 3.45), wall_temperature(6.0, 1.6) - 1.5);
  EXPECT_GT(wall_temperature(3.0, 0.85), wall_temperature(6.0, 1.6) + 1.0);
}

}  // namespace
}  // namespace vantage::sim
