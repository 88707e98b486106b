#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "eval/plane_indexes.hpp"
#include "sim/mesh_io/surface_sampling.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::eval {
namespace {

using thermal_model::Plane;
using thermal_model::PlaneLabel;
using V = Eigen::Vector3d;

// A 6 × 4 × 3 m box room seen from inside: four walls, a floor and a ceiling, every side exposed inwards.
sim::TriangleMesh BoxRoom() {
  sim::TriangleMesh mesh;
  sim::AddQuad(mesh, V(0, 0, 0), V(6, 0, 0), V(0, 4, 0), sim::SurfaceClass::kFloor);
  sim::AddQuad(mesh, V(0, 0, 3), V(0, 4, 0), V(6, 0, 0), sim::SurfaceClass::kCeiling);
  sim::AddQuad(mesh, V(0, 0, 0), V(0, 4, 0), V(0, 0, 3), sim::SurfaceClass::kWall);  // x = 0, faces +x
  sim::AddQuad(mesh, V(6, 0, 0), V(0, 0, 3), V(0, 4, 0), sim::SurfaceClass::kWall);  // x = 6, faces −x
  sim::AddQuad(mesh, V(0, 0, 0), V(0, 0, 3), V(6, 0, 0), sim::SurfaceClass::kWall);  // y = 0, faces +y
  sim::AddQuad(mesh, V(0, 4, 0), V(6, 0, 0), V(0, 0, 3), sim::SurfaceClass::kWall);  // y = 4, faces −y
  return mesh;
}

// An estimated plane over the parallelogram corner, corner + u, corner + u + v, corner + v, facing u × v.
Plane Rectangle(PlaneLabel label, const V& corner, const V& u, const V& v) {
  Plane plane;
  plane.label = label;
  plane.normal = u.cross(v).normalized();
  plane.offset_m = plane.normal.dot(corner);
  plane.vertices = {corner, corner + u, corner + u + v, corner + v};
  plane.centroid = corner + (u + v) / 2.0;
  plane.area_m2 = u.cross(v).norm();
  return plane;
}

// The room's surfaces as a perfect plane map would report them; index 2 is the wall x = 0.
std::vector<Plane> PerfectMap() {
  return {Rectangle(PlaneLabel::kFloor, V(0, 0, 0), V(6, 0, 0), V(0, 4, 0)),
          Rectangle(PlaneLabel::kCeiling, V(0, 0, 3), V(0, 4, 0), V(6, 0, 0)),
          Rectangle(PlaneLabel::kWall, V(0, 0, 0), V(0, 4, 0), V(0, 0, 3)),
          Rectangle(PlaneLabel::kWall, V(6, 0, 0), V(0, 0, 3), V(0, 4, 0)),
          Rectangle(PlaneLabel::kWall, V(0, 0, 0), V(0, 0, 3), V(6, 0, 0)),
          Rectangle(PlaneLabel::kWall, V(0, 4, 0), V(6, 0, 0), V(0, 0, 3))};
}

const PlaneIndexes& IndexesOfWallAtXZero(const PlaneMapScore& score, const std::vector<GroundTruthPlane>& truth) {
  for (const auto& indexes : score.planes) {
    const auto& plane = truth[indexes.ground_truth_id];
    if (plane.label == PlaneLabel::kWall && plane.normal.x() > 0.5) return indexes;
  }
  throw std::logic_error("no wall at x = 0");
}

TEST(PlaneIndexes, PerfectMapScoresZero) {
  const auto truth = PlaneRegions(BoxRoom());
  ASSERT_EQ(truth.size(), 6u);
  const PlaneMapScore score = ScorePlanes(truth, PerfectMap());
  EXPECT_EQ(score.judged, 6u);
  EXPECT_EQ(score.found, 6u);
  EXPECT_DOUBLE_EQ(score.found_share, 1.0);
  // The visible centroid is the samples' (a low-discrepancy set): within a few millimetres of the area centroid.
  EXPECT_LT(score.centre_distance_max_m, 0.005);
  EXPECT_LT(score.vertex_distance_max_m, 1e-9);
  EXPECT_LT(score.angle_max_deg, 1e-6);
  // The truth's outline is snapped onto the region's edges: the outlines agree to the 5 mm they are sampled at.
  EXPECT_LT(score.boundary_error_max_m, 0.005);
  // Samples exactly on a polygon's edge may fall either side.
  EXPECT_NEAR(score.labelled_area_share, 1.0, 1e-3);
  EXPECT_NEAR(score.visible_structural_area_m2, 2 * 24.0 + 2 * 12.0 + 2 * 18.0, 1e-6);
  EXPECT_EQ(score.false_structural, 0u);
  EXPECT_EQ(score.false_other, 0u);
  for (const auto& plane : score.planes) {
    EXPECT_TRUE(plane.label_correct);
    EXPECT_EQ(plane.pieces, 1u);
  }
}

TEST(PlaneIndexes, ShiftedAndTiltedWallGivesTheHandComputedIndexes) {
  const auto truth = PlaneRegions(BoxRoom());
  std::vector<Plane> map = PerfectMap();
  // The wall x = 0 turned 2° about the horizontal line through its centre (0, 2, 1.5) along y, then moved 3 cm
  // along its normal: the centre moves 3 cm (dc), the top and bottom edges 1.5 m · sin 2° off (dv = 0.03 + that),
  // and the normals differ by 2° (a).
  const double tilt = 2.0 * M_PI / 180.0;
  const Eigen::Isometry3d move =
      Eigen::Translation3d(0.03, 2, 1.5) * Eigen::AngleAxisd(tilt, V::UnitY()) * Eigen::Translation3d(0, -2, -1.5);
  Plane& wall = map[2];
  for (auto& vertex : wall.vertices) vertex = move * vertex;
  wall.normal = move.linear() * wall.normal;
  wall.offset_m = wall.normal.dot(wall.vertices[0]);
  const PlaneMapScore score = ScorePlanes(truth, map);
  const PlaneIndexes& moved = IndexesOfWallAtXZero(score, truth);
  EXPECT_TRUE(moved.found);
  EXPECT_EQ(moved.matched, 2);
  EXPECT_NEAR(moved.centre_distance_m, 0.03, 0.005);
  EXPECT_NEAR(moved.vertex_distance_m, 0.03 + 1.5 * std::sin(tilt), 1e-9);
  EXPECT_NEAR(moved.angle_deg, 2.0, 1e-9);
  EXPECT_NEAR(score.angle_max_deg, 2.0, 1e-9);
  EXPECT_NEAR(score.vertex_distance_max_m, 0.03 + 1.5 * std::sin(tilt), 1e-9);
  // Projected onto the true plane the tilted wall is 3 cos 2° high: its top and bottom edges 0.9 mm in.
  EXPECT_NEAR(moved.boundary_error_m, 1.5 * (1.0 - std::cos(tilt)), 0.003);
  EXPECT_EQ(score.found, 6u);
}

TEST(PlaneIndexes, MissingPlaneLowersTheFoundShare) {
  const auto truth = PlaneRegions(BoxRoom());
  std::vector<Plane> map = PerfectMap();
  map.erase(map.begin() + 2);
  const PlaneMapScore score = ScorePlanes(truth, map);
  EXPECT_EQ(score.found, 5u);
  EXPECT_NEAR(score.found_share, 5.0 / 6.0, 1e-12);
  const PlaneIndexes& missing = IndexesOfWallAtXZero(score, truth);
  EXPECT_FALSE(missing.found);
  EXPECT_EQ(missing.matched, -1);
  EXPECT_NEAR(score.labelled_area_share, (108.0 - 12.0) / 108.0, 1e-3);
}

TEST(PlaneIndexes, SpuriousAndMislabelledPlanesAreFalse) {
  const auto truth = PlaneRegions(BoxRoom());
  std::vector<Plane> map = PerfectMap();
  map.push_back(Rectangle(PlaneLabel::kWall, V(3, 0.5, 0.2), V(0, 0, 2), V(0, 2, 0)));      // a wall in mid-room
  map.push_back(Rectangle(PlaneLabel::kOther, V(1, 1, 0.75), V(1.2, 0, 0), V(0, 0.8, 0)));  // a table top
  map.push_back(Rectangle(PlaneLabel::kCeiling, V(0, 0, 0.01), V(6, 0, 0), V(0, 4, 0)));    // the floor, as ceiling
  const PlaneMapScore score = ScorePlanes(truth, map);
  EXPECT_EQ(score.false_structural, 2u);
  EXPECT_EQ(score.false_structural_on_other_surface, 1u);
  EXPECT_EQ(score.false_other, 1u);
  EXPECT_EQ(score.false_plane_indexes, (std::vector<int>{6, 8, 7}));
  EXPECT_EQ(score.found, 6u);  // the true planes are still all found
}

TEST(PlaneIndexes, SplitPlaneIsJudgedAsTheUnionOfItsPiecesAndCountedOverSegmented) {
  const auto truth = PlaneRegions(BoxRoom());
  std::vector<Plane> map = PerfectMap();
  // The wall x = 0 as two pieces, 1.5 m and 2.5 m wide, though the scans saw it whole.
  map[2] = Rectangle(PlaneLabel::kWall, V(0, 0, 0), V(0, 1.5, 0), V(0, 0, 3));
  map.push_back(Rectangle(PlaneLabel::kWall, V(0, 1.5, 0), V(0, 2.5, 0), V(0, 0, 3)));
  const PlaneMapScore score = ScorePlanes(truth, map);
  const PlaneIndexes& split = IndexesOfWallAtXZero(score, truth);
  EXPECT_TRUE(split.found);
  EXPECT_EQ(split.pieces, 2u);
  EXPECT_EQ(split.visible_patches, 1u);
  EXPECT_EQ(split.matched, 6);  // the larger piece
  EXPECT_NEAR(split.matched_share, 2.5 / 4.0, 0.01);
  EXPECT_NEAR(split.coverage_share, 1.0, 1e-3);
  // The pieces' area-weighted centre is the wall's.
  EXPECT_LT(split.centre_distance_m, 0.005);
  EXPECT_EQ(score.over_segmented, 1u);
  EXPECT_EQ(score.false_structural, 0u);
}

TEST(PlaneIndexes, PlaneSeenInTwoPatchesAsTwoPiecesIsNotOverSegmented) {
  const sim::TriangleMesh room = BoxRoom();
  // Scan points everywhere but behind a column standing against the wall x = 0: the wall's band y in [1.5, 2.5] and
  // the floor and ceiling there.
  std::vector<Eigen::Vector3d> points;
  for (const auto& sample : sim::SampleSurface(room, 0.01)) {
    const bool hidden = sample.point.x() < 0.2 && sample.point.y() > 1.5 && sample.point.y() < 2.5;
    if (!hidden) points.push_back(sample.point);
  }
  const auto truth = GroundTruthPlanes(room, points);
  std::vector<Plane> map = PerfectMap();
  map[2] = Rectangle(PlaneLabel::kWall, V(0, 0, 0), V(0, 1.5, 0), V(0, 0, 3));
  map.push_back(Rectangle(PlaneLabel::kWall, V(0, 2.5, 0), V(0, 1.5, 0), V(0, 0, 3)));
  const PlaneMapScore score = ScorePlanes(truth, map);
  const PlaneIndexes& wall = IndexesOfWallAtXZero(score, truth);
  EXPECT_NEAR(wall.visible_area_m2, 9.0, 0.2);  // 2 cm either side of the band are within reach of a point
  EXPECT_EQ(wall.visible_patches, 2u);
  EXPECT_EQ(wall.pieces, 2u);
  EXPECT_TRUE(wall.found);
  EXPECT_LT(wall.centre_distance_m, 0.01);
  EXPECT_LT(wall.boundary_error_m, 0.05);
  EXPECT_EQ(score.over_segmented, 0u);
}

TEST(PlaneIndexes, PlanesInWorldMovesPlanesRigidly) {
  const Eigen::Isometry3d world_from_mission = Eigen::Translation3d(1, -2, 0.5) * Eigen::AngleAxisd(0.3, V::UnitZ());
  const std::vector<Plane> mission{Rectangle(PlaneLabel::kWall, V(1, 0, 0), V(0, 4, 0), V(0, 0, 3))};  // faces +x
  const auto world = PlanesInWorld(mission, world_from_mission);
  ASSERT_EQ(world.size(), 1u);
  for (const auto& vertex : world[0].vertices) EXPECT_NEAR(world[0].normal.dot(vertex), world[0].offset_m, 1e-12);
  EXPECT_NEAR((world[0].normal - world_from_mission.linear() * V::UnitX()).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace vantage::eval
