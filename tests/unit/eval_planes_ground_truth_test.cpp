#include <gtest/gtest.h>

#include <map>

#include "eval/plane_ground_truth.hpp"
#include "sim/mesh_io/mesh.hpp"
#include "sim/mesh_io/surface_sampling.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::eval {
namespace {

using thermal_model::PlaneLabel;

std::map<PlaneLabel, int> CountByLabel(const std::vector<GroundTruthPlane>& planes) {
  std::map<PlaneLabel, int> counts;
  for (const auto& plane : planes) ++counts[plane.label];
  return counts;
}

// two_rooms (sim/worlds/two_rooms.cpp): each room has four walls, one of them the dividing wall's face with the door
// (three quads around the opening, one region with a notch), so 8 walls; the two rooms' floors and the 0.2 m floor
// strip through the door touch along T-junctions, so 1 floor; the ceilings are 2 (the dividing wall's top is not
// exposed, the lintel's underside is a door face).
TEST(PlaneGroundTruth, TwoRoomsRegionsFollowTheConstruction) {
  const sim::World world = sim::MakeWorld("two_rooms", 1);
  PlaneGroundTruthSettings settings;
  settings.include_other_classes = false;
  const auto planes = PlaneRegions(world.mesh, settings);
  const auto counts = CountByLabel(planes);
  EXPECT_EQ(counts.at(PlaneLabel::kWall), 8);
  EXPECT_EQ(counts.at(PlaneLabel::kFloor), 1);
  EXPECT_EQ(counts.at(PlaneLabel::kCeiling), 2);
  EXPECT_EQ(counts.count(PlaneLabel::kOther), 0u);

  int door_walls = 0;
  for (const auto& plane : planes) {
    EXPECT_EQ(plane.id, static_cast<std::uint32_t>(&plane - planes.data()));
    if (plane.label == PlaneLabel::kFloor) {
      EXPECT_NEAR(plane.normal.z(), 1.0, 1e-9);
      EXPECT_NEAR(plane.offset_m, 0.0, 1e-9);
    }
    if (plane.label == PlaneLabel::kCeiling) {
      EXPECT_NEAR(plane.normal.z(), -1.0, 1e-9);
      EXPECT_NEAR(plane.offset_m, -3.0, 1e-9);  // −z = −3 at the ceiling
    }
    if (plane.label != PlaneLabel::kWall) continue;
    EXPECT_NEAR(plane.normal.z(), 0.0, 1e-9);
    // Every sample visible: the visible area is the region's, its outline (snapped to the region's edges) the wall's
    // rectangle less the door.
    EXPECT_NEAR(plane.visible_area_m2, plane.area_m2, 1e-6 * plane.area_m2);
    ASSERT_EQ(plane.visible_outline.size(), 1u);
    EXPECT_NEAR(thermal_model::Area(plane.visible_outline[0]), plane.area_m2, 0.005 * plane.area_m2);
    const bool with_door = std::abs(plane.area_m2 - (5.0 * 3.0 - 1.0 * 2.1)) < 1e-9;
    door_walls += with_door ? 1 : 0;
    if (!with_door) {
      EXPECT_TRUE(std::abs(plane.area_m2 - 21.0) < 1e-9 || std::abs(plane.area_m2 - 15.0) < 1e-9) << plane.area_m2;
    }
  }
  EXPECT_EQ(door_walls, 2);
}

TEST(PlaneGroundTruth, OtherClassesBecomeOtherRegions) {
  const sim::World world = sim::MakeWorld("two_rooms", 1);
  const auto planes = PlaneRegions(world.mesh);
  const auto counts = CountByLabel(planes);
  EXPECT_EQ(counts.at(PlaneLabel::kWall), 8);
  // The column's four sides, each box's four sides and top, the door opening's three faces.
  EXPECT_EQ(counts.at(PlaneLabel::kOther), 4 + 3 * 5 + 3);
}

TEST(PlaneGroundTruth, OnlyWhatTheScansSawCounts) {
  const sim::World world = sim::MakeWorld("two_rooms", 1);
  PlaneGroundTruthSettings settings;
  settings.include_other_classes = false;
  // Scan points on room A's surfaces only (x < 6.9, 10 cm short of its dividing wall), and only below 1.5 m.
  std::vector<Eigen::Vector3d> points;
  for (const auto& sample : sim::SampleSurface(world.mesh, 0.01)) {
    if (sample.point.x() < 6.9 && sample.point.z() < 1.5) points.push_back(sample.point);
  }
  const auto planes = GroundTruthPlanes(world.mesh, points, settings);
  ASSERT_EQ(planes.size(), 11u);
  int seen_walls = 0;
  for (const auto& plane : planes) {
    Eigen::AlignedBox3d box;
    for (const auto t : plane.triangles) {
      for (const auto corner : world.mesh.triangles[t]) box.extend(world.mesh.vertices[corner]);
    }
    if (box.min().x() >= 6.95) {  // room A's dividing wall and all of room B
      EXPECT_EQ(plane.visible_area_m2, 0.0);
      EXPECT_TRUE(plane.visible_outline.empty());
    } else if (plane.label == PlaneLabel::kCeiling) {
      EXPECT_EQ(plane.visible_area_m2, 0.0);
    } else if (plane.label == PlaneLabel::kWall) {
      ++seen_walls;
      // Below 1.5 m and short of x = 6.9: 5 × 1.5 m for the end wall, 6.9 × 1.5 m for the long ones.
      const double length = std::abs(plane.normal.x()) > 0.5 ? 5.0 : std::min(box.max().x(), 6.9) - box.min().x();
      EXPECT_NEAR(plane.visible_area_m2, length * 1.5, 0.03 * length * 1.5);
      EXPECT_NEAR(plane.visible_centroid.z(), 0.75, 0.03);
      ASSERT_EQ(plane.visible_outline.size(), 1u);
      EXPECT_NEAR(thermal_model::Area(plane.visible_outline[0]), plane.visible_area_m2, 0.03 * plane.visible_area_m2);
    }
  }
  EXPECT_EQ(seen_walls, 3);
}

// A mesh file's wall is a closed box (tests/data/worlds/make_office_wing.py), its bottom face lying on the floor
// facing down. The floor's points around the wall's foot come within visible_distance_m of that face's edge, yet no
// scanner sees it: it is buried, and so is the floor under the box. Analytic truth: the 4 x 4 m floor less the
// box's 1 x 1 m footprint is seen, 15 m2 centred at x = y = (16 * 2 - 1 * 1.5) / 15; the bottom face not at all.
TEST(PlaneGroundTruth, FacesBackToBackWithAnotherSurfaceAreNeverSeen) {
  sim::TriangleMesh mesh;
  sim::AddQuad(mesh, {0, 0, 0}, {4, 0, 0}, {0, 4, 0}, sim::SurfaceClass::kFloor);
  sim::AddBox(mesh, {1, 1, 0}, {2, 2, 3}, sim::SurfaceClass::kWall, /*with_top=*/true, /*with_bottom=*/true);
  // The scans see every exposed surface: the floor off the footprint and the box's sides and top.
  std::vector<Eigen::Vector3d> points;
  for (const auto& sample : sim::SampleSurface(mesh, 0.01)) {
    const bool under_box = sample.point.z() < 1e-9 && sample.point.x() > 1.0 && sample.point.x() < 2.0 &&
                           sample.point.y() > 1.0 && sample.point.y() < 2.0;
    if (!under_box) points.push_back(sample.point);
  }
  const auto planes = GroundTruthPlanes(mesh, points);
  int floors = 0, bottoms = 0;
  for (const auto& plane : planes) {
    if (plane.label == PlaneLabel::kFloor) {
      ++floors;
      EXPECT_NEAR(plane.visible_area_m2, 15.0, 0.02);
      EXPECT_NEAR(plane.visible_centroid.x(), 30.5 / 15.0, 0.005);
      EXPECT_NEAR(plane.visible_centroid.y(), 30.5 / 15.0, 0.005);
    } else if (plane.normal.z() < -0.99) {
      ++bottoms;
      EXPECT_NEAR(plane.offset_m, 0.0, 1e-9);
      EXPECT_EQ(plane.visible_area_m2, 0.0);
      EXPECT_TRUE(plane.visible_outline.empty());
    } else if (plane.label == PlaneLabel::kWall) {
      // The sides and the top stay fully seen.
      EXPECT_NEAR(plane.visible_area_m2, plane.area_m2, 0.01 * plane.area_m2);
    }
  }
  EXPECT_EQ(floors, 1);
  EXPECT_EQ(bottoms, 1);
}

// A far or grazing wall gets its scan lines far apart. Lines 8 cm apart (four times the 2 cm visible distance) saw
// the 4 x 3 m wall whole: all of it counts as seen, centred on the wall, where the points alone would cover about
// half of it. Lines 30 cm apart did not see what lies between them: the seen part stays a set of stripes.
TEST(PlaneGroundTruth, GapsBetweenScanLinesUpToTheClosingGapCountAsSeen) {
  sim::TriangleMesh mesh;
  sim::AddQuad(mesh, {0, 0, 0}, {4, 0, 0}, {0, 0, 3}, sim::SurfaceClass::kWall);
  const auto seen_with_lines = [&](double line_spacing_m) {
    std::vector<Eigen::Vector3d> points;
    for (double z = 0.0; z <= 3.0 + 1e-9; z += line_spacing_m) {
      for (double x = 0.0; x <= 4.0 + 1e-9; x += 0.01) points.emplace_back(x, 0.0, z);
    }
    const auto planes = GroundTruthPlanes(mesh, points);
    EXPECT_EQ(planes.size(), 1u);
    return planes.front();
  };
  const GroundTruthPlane dense = seen_with_lines(0.08);
  // Less the 2 cm beyond the top line (z = 2.96): 11.92 m2; between lines, the wall's edge cells (1.5 cm) stay as
  // the points left them.
  EXPECT_NEAR(dense.visible_area_m2, 11.92, 0.15);
  EXPECT_NEAR(dense.visible_centroid.x(), 2.0, 0.01);
  EXPECT_NEAR(dense.visible_centroid.z(), 1.5, 0.01);
  ASSERT_EQ(dense.visible_outline.size(), 1u);
  EXPECT_NEAR(thermal_model::Area(dense.visible_outline[0]), 11.92, 0.12);
  // 11 lines, each seen in a band of about 2 x 2 cm, the band's samples 3 cm apart: well under half of the wall.
  const GroundTruthPlane sparse = seen_with_lines(0.30);
  EXPECT_LT(sparse.visible_area_m2, 0.25 * 12.0);
  EXPECT_GT(sparse.visible_area_m2, 0.05 * 12.0);
}

}  // namespace
}  // namespace vantage::eval
