#include <gtest/gtest.h>

#include <algorithm>

#include "thermal_polygon_shapes.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {
namespace {

using test_shapes::LShape;
using test_shapes::Square;
using test_shapes::WallWithWindowAndDoor;

TEST(PolygonMeasures, SignedAreaIsPositiveCounterClockwise) {
  auto ring = Square().outline;
  EXPECT_DOUBLE_EQ(SignedArea(ring), 16.0);
  std::reverse(ring.begin(), ring.end());
  EXPECT_DOUBLE_EQ(SignedArea(ring), -16.0);
  EXPECT_EQ(SignedArea({{0, 0}, {1, 1}}), 0.0);
}

TEST(PolygonMeasures, AreaRemovesHoles) {
  EXPECT_NEAR(Area(LShape()), 12.0, 1e-12);
  EXPECT_NEAR(Area(WallWithWindowAndDoor()), test_shapes::kWallArea_m2, 1e-12);
}

TEST(PolygonMeasures, AreaCentroidOfAnLAndOfAWallWithOpenings) {
  // The L: the square's centroid (2, 2) weighted 16 less the quarter's (3, 3) weighted 4, over 12.
  const Eigen::Vector2d l = AreaCentroid(LShape());
  EXPECT_NEAR(l.x(), 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(l.y(), 5.0 / 3.0, 1e-12);
  // The wall: 18 m² at (3, 1.5) less the door (1.89 m² at (4.45, 1.05)) and the window (1.8 m² at (1.75, 1.6)).
  const Eigen::Vector2d expected =
      (18.0 * Eigen::Vector2d(3, 1.5) - 1.89 * Eigen::Vector2d(4.45, 1.05) - 1.8 * Eigen::Vector2d(1.75, 1.6)) / 14.31;
  const Eigen::Vector2d wall = AreaCentroid(WallWithWindowAndDoor());
  EXPECT_NEAR(wall.x(), expected.x(), 1e-12);
  EXPECT_NEAR(wall.y(), expected.y(), 1e-12);
  // Far from the frame's origin the centroid keeps its precision.
  Polygon2 far = LShape();
  for (auto& vertex : far.outline) vertex += Eigen::Vector2d(1e5, -2e5);
  EXPECT_NEAR(AreaCentroid(far).x(), 1e5 + 5.0 / 3.0, 1e-7);
}

TEST(PolygonMeasures, ContainsExcludesHolesAndNotches) {
  const Polygon2 wall = WallWithWindowAndDoor();
  EXPECT_TRUE(Contains(wall, {0.5, 0.5}));
  EXPECT_TRUE(Contains(wall, {4.45, 2.5}));   // above the door
  EXPECT_FALSE(Contains(wall, {4.45, 1.0}));  // in the door
  EXPECT_FALSE(Contains(wall, {1.7, 1.6}));   // in the window
  EXPECT_FALSE(Contains(wall, {6.5, 1.0}));
  EXPECT_FALSE(Contains(LShape(), {3, 3}));
  EXPECT_TRUE(Contains(LShape(), {1, 3}));
}

}  // namespace
}  // namespace vantage::thermal_model
