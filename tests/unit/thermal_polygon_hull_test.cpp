#include <gtest/gtest.h>

#include "thermal_polygon_shapes.hpp"
#include "vantage/thermal_model/concave_hull.hpp"
#include "vantage/thermal_model/douglas_peucker.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {
namespace {

using test_shapes::Perimeter;
using test_shapes::SamplePoints;

constexpr double kSpacing_m = 0.02;

// The hull's area is the shape's to within a band one point spacing wide along every edge.
void ExpectArea(const Polygon2& hull, const Polygon2& shape, double band_m) {
  EXPECT_NEAR(Area(hull), Area(shape), Perimeter(shape) * band_m);
}

TEST(ConcaveHull, SquareIsOneRingOfFourCorners) {
  const Polygon2 square = test_shapes::Square();
  const auto hull = ConcaveHull(SamplePoints(square, kSpacing_m), {});
  ASSERT_EQ(hull.size(), 1u);
  EXPECT_TRUE(hull[0].holes.empty());
  EXPECT_NEAR(Area(hull[0]), 16.0, 1e-6);  // the outermost points are the square's edges
  EXPECT_GT(SignedArea(hull[0].outline), 0.0);
  EXPECT_EQ(hull[0].outline.size(), 4u);
}

TEST(ConcaveHull, LShapeKeepsItsReflexCorner) {
  const Polygon2 l = test_shapes::LShape();
  const auto hull = ConcaveHull(SamplePoints(l, kSpacing_m), {});
  ASSERT_EQ(hull.size(), 1u);
  EXPECT_TRUE(hull[0].holes.empty());
  ExpectArea(hull[0], l, kSpacing_m);
  EXPECT_FALSE(Contains(hull[0], {3.0, 3.0}));
  EXPECT_EQ(SimplifyPolygon(hull[0], 0.03).outline.size(), 6u);
}

TEST(ConcaveHull, WindowIsAHoleAndDoorANotch) {
  const Polygon2 wall = test_shapes::WallWithWindowAndDoor();
  const auto hull = ConcaveHull(SamplePoints(wall, kSpacing_m), {});
  ASSERT_EQ(hull.size(), 1u);
  ASSERT_EQ(hull[0].holes.size(), 1u);
  EXPECT_LT(SignedArea(hull[0].holes[0]), 0.0);  // holes clockwise
  ExpectArea(hull[0], wall, kSpacing_m);
  EXPECT_NEAR(std::abs(SignedArea(hull[0].holes[0])), 1.8, Perimeter({wall.holes[0], {}}) * kSpacing_m);
  EXPECT_FALSE(Contains(hull[0], {4.45, 1.0}));
  EXPECT_FALSE(Contains(hull[0], {1.75, 1.6}));
  const Polygon2 simplified = SimplifyPolygon(hull[0], 0.03);
  EXPECT_EQ(simplified.outline.size(), 8u);
  ASSERT_EQ(simplified.holes.size(), 1u);
  EXPECT_EQ(simplified.holes[0].size(), 4u);
}

TEST(ConcaveHull, JitteredPointsStillSimplifyToTheShapesCorners) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Polygon2 wall = test_shapes::WallWithWindowAndDoor();
    const auto hull = ConcaveHull(SamplePoints(wall, kSpacing_m, 0.01, seed), {});
    ASSERT_EQ(hull.size(), 1u);
    ASSERT_EQ(hull[0].holes.size(), 1u);
    ExpectArea(hull[0], wall, kSpacing_m);
    const Polygon2 simplified = SimplifyPolygon(hull[0], 0.03);
    EXPECT_EQ(simplified.outline.size(), 8u) << "seed " << seed;
    ASSERT_EQ(simplified.holes.size(), 1u);
    EXPECT_EQ(simplified.holes[0].size(), 4u) << "seed " << seed;
    for (const auto& vertex : simplified.outline) {
      double nearest = 1e9;
      for (const auto& corner : wall.outline) nearest = std::min(nearest, (vertex - corner).norm());
      EXPECT_LT(nearest, 0.05) << "seed " << seed;
    }
  }
}

TEST(ConcaveHull, SamplingGapsCloseButADoorwayStays) {
  // Points 6 cm apart (sparser than the 5 cm cells, so rows of cells stay empty) and 5 cm wide scan shadows.
  std::vector<Eigen::Vector2d> points;
  for (const auto& point : SamplePoints({{{0, 0}, {2, 0}, {2, 3}, {0, 3}}, {}}, 0.06)) points.push_back(point);
  for (const auto& point : SamplePoints({{{2.9, 0}, {5, 0}, {5, 3}, {2.9, 3}}, {}}, 0.02)) {
    const bool in_shadow = (point.x() > 3.5 && point.x() < 3.55) || (point.y() > 1.2 && point.y() < 1.25);
    if (!in_shadow) points.push_back(point);
  }
  const auto hull = ConcaveHull(points, {});
  ASSERT_EQ(hull.size(), 2u);  // the 0.9 m doorway between the two stays open
  for (const auto& polygon : hull) {
    EXPECT_TRUE(polygon.holes.empty());
    EXPECT_EQ(SimplifyPolygon(polygon, 0.03).outline.size(), 4u);
  }
  EXPECT_NEAR(Area(hull[0]), 2.1 * 3.0, 10.2 * kSpacing_m);  // largest first
  EXPECT_NEAR(Area(hull[1]), 2.0 * 3.0, 10.0 * 0.06);
  EXPECT_FALSE(Contains(hull[0], {2.45, 1.5}));
  EXPECT_FALSE(Contains(hull[1], {2.45, 1.5}));
}

TEST(ConcaveHull, MinWidthOpensAwayASliverOfTheFloorsPoints) {
  // The wall's points and, across the door's bottom, a 2 cm row of floor points within the wall's inlier distance.
  const Polygon2 wall = test_shapes::WallWithWindowAndDoor();
  std::vector<Eigen::Vector2d> points = SamplePoints(wall, kSpacing_m);
  for (double u = 4.0; u <= 4.9; u += kSpacing_m) points.push_back({u, 0.01});
  const auto kept = ConcaveHull(points, {});
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_TRUE(Contains(kept[0], {4.45, 0.01}));  // the sliver closes the door's bottom
  const auto opened =
      ConcaveHull(points, {.cell_m = 0.05, .closing_gap_m = 0.15, .min_area_m2 = 0.25, .min_width_m = 0.1});
  ASSERT_EQ(opened.size(), 1u);
  EXPECT_FALSE(Contains(opened[0], {4.45, 0.01}));
  ExpectArea(opened[0], wall, kSpacing_m);
  const Polygon2 simplified = SimplifyPolygon(opened[0], 0.03);
  EXPECT_EQ(simplified.outline.size(), 8u);
  ASSERT_EQ(simplified.holes.size(), 1u);
  EXPECT_EQ(simplified.holes[0].size(), 4u);
}

TEST(ConcaveHull, SmallPatchesAreDropped) {
  std::vector<Eigen::Vector2d> points = SamplePoints(test_shapes::Square(), kSpacing_m);
  for (const auto& point : SamplePoints({{{6, 0}, {6.3, 0}, {6.3, 0.3}, {6, 0.3}}, {}}, kSpacing_m)) {
    points.push_back(point);  // 0.09 m², below the 0.25 m² default
  }
  EXPECT_EQ(ConcaveHull(points, {}).size(), 1u);
  EXPECT_EQ(ConcaveHull(points, {.cell_m = 0.05, .closing_gap_m = 0.15, .min_area_m2 = 0.05}).size(), 2u);
  EXPECT_TRUE(ConcaveHull({}, {}).empty());
}

}  // namespace
}  // namespace vantage::thermal_model
