#include <gtest/gtest.h>

#include <cmath>

#include "thermal_polygon_shapes.hpp"
#include "vantage/thermal_model/concave_hull.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {
namespace {

std::vector<Eigen::Vector2d> AllVertexes(const Polygon2& polygon) {
  std::vector<Eigen::Vector2d> vertexes = polygon.outline;
  for (const auto& hole : polygon.holes) vertexes.insert(vertexes.end(), hole.begin(), hole.end());
  return vertexes;
}

// The triangles tile the polygon: each counter-clockwise and inside it, their areas adding to the polygon's.
void ExpectTiles(const Polygon2& polygon) {
  const std::vector<std::uint32_t> triangles = Triangulate(polygon);
  const std::vector<Eigen::Vector2d> vertexes = AllVertexes(polygon);
  ASSERT_EQ(triangles.size() % 3, 0u);
  ASSERT_FALSE(triangles.empty());
  double area = 0.0;
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    for (std::size_t k = 0; k < 3; ++k) ASSERT_LT(triangles[t + k], vertexes.size());
    const std::vector<Eigen::Vector2d> triangle{vertexes[triangles[t]], vertexes[triangles[t + 1]],
                                                vertexes[triangles[t + 2]]};
    const double triangle_area = SignedArea(triangle);
    EXPECT_GT(triangle_area, 0.0) << "triangle " << t / 3;
    area += triangle_area;
    const Eigen::Vector2d centre = (triangle[0] + triangle[1] + triangle[2]) / 3.0;
    EXPECT_TRUE(Contains(polygon, centre)) << "triangle " << t / 3 << " centre " << centre.transpose();
  }
  EXPECT_NEAR(area, Area(polygon), 1e-9 * std::max(1.0, Area(polygon)));
}

TEST(PolygonTriangulation, SquareIsTwoTriangles) {
  ExpectTiles(test_shapes::Square());
  EXPECT_EQ(Triangulate(test_shapes::Square()).size(), 6u);
}

TEST(PolygonTriangulation, LShape) { ExpectTiles(test_shapes::LShape()); }

TEST(PolygonTriangulation, WallWithAWindowHoleAndADoorNotch) {
  const Polygon2 wall = test_shapes::WallWithWindowAndDoor();
  ExpectTiles(wall);
  // n + 2h − 2 triangles for n vertexes and h holes.
  EXPECT_EQ(Triangulate(wall).size(), 3u * (12 + 2 - 2));
}

TEST(PolygonTriangulation, ClockwiseOutlineAndSeveralHolesInAnyOrientation) {
  Polygon2 facade{{{0, 0}, {0, 3}, {10, 3}, {10, 0}}, {}};  // clockwise on purpose
  for (int window = 0; window < 4; ++window) {
    const double u = 1.0 + 2.3 * window;
    std::vector<Eigen::Vector2d> hole{{u, 1}, {u + 1.2, 1}, {u + 1.2, 2}, {u, 2}};  // counter-clockwise
    if (window % 2 == 1) std::reverse(hole.begin(), hole.end());
    facade.holes.push_back(hole);
  }
  ExpectTiles(facade);
  EXPECT_NEAR(Area(facade), 30.0 - 4 * 1.2, 1e-12);
}

TEST(PolygonTriangulation, TracedHullRingsWithManyVertexes) {
  // A jittered wall's unsimplified hull: hundreds of short axis-aligned steps.
  const auto points = test_shapes::SamplePoints(test_shapes::WallWithWindowAndDoor(), 0.02, 0.01);
  const auto hull = ConcaveHull(points, {});
  ASSERT_EQ(hull.size(), 1u);
  ExpectTiles(hull.front());
}

}  // namespace
}  // namespace vantage::thermal_model
