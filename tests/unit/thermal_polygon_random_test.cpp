#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "vantage/thermal_model/concave_hull.hpp"
#include "vantage/thermal_model/douglas_peucker.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

// The polygon steps on random shapes: unions of rectangles less rectangular holes, turned, jittered and sampled
// sparsely or densely. Whatever the shape, the hull and its simplification must stay simple polygons (no edge of
// any ring crossing another), or the triangulation cannot tile them.
namespace vantage::thermal_model {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool ProperlyCross(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b) {
  const double d1 = Cross(q - p, a - p), d2 = Cross(q - p, b - p);
  const double d3 = Cross(b - a, p - a), d4 = Cross(b - a, q - a);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

int Crossings(const Polygon2& polygon) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges;
  const auto add = [&](const std::vector<Eigen::Vector2d>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) edges.push_back({ring[i], ring[(i + 1) % ring.size()]});
  };
  add(polygon.outline);
  for (const auto& hole : polygon.holes) add(hole);
  int crossings = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      crossings += ProperlyCross(edges[i].first, edges[i].second, edges[j].first, edges[j].second) ? 1 : 0;
    }
  }
  return crossings;
}

void ExpectTiles(const Polygon2& polygon, const std::string& what) {
  std::vector<Eigen::Vector2d> vertexes = polygon.outline;
  for (const auto& hole : polygon.holes) vertexes.insert(vertexes.end(), hole.begin(), hole.end());
  const auto triangles = Triangulate(polygon);
  double area = 0.0;
  int outside = 0, clockwise = 0;
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const std::vector<Eigen::Vector2d> triangle{vertexes[triangles[t]], vertexes[triangles[t + 1]],
                                                vertexes[triangles[t + 2]]};
    const double triangle_area = SignedArea(triangle);
    clockwise += triangle_area <= 0.0 ? 1 : 0;
    outside += Contains(polygon, (triangle[0] + triangle[1] + triangle[2]) / 3.0) ? 0 : 1;
    area += triangle_area;
  }
  EXPECT_EQ(Crossings(polygon), 0) << what;
  EXPECT_EQ(clockwise, 0) << what;
  EXPECT_EQ(outside, 0) << what;
  EXPECT_NEAR(area, Area(polygon), 1e-6 * std::max(1.0, Area(polygon))) << what;
}

TEST(PolygonRandomShapes, HullsAndTheirSimplificationsAreSimpleAndTile) {
  std::mt19937 random(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Eigen::AlignedBox2d> parts, openings;
    for (int r = 1 + static_cast<int>(unit(random) * 5); r > 0; --r) {
      const Eigen::Vector2d corner(unit(random) * 8, unit(random) * 4);
      parts.emplace_back(corner, corner + Eigen::Vector2d(0.5 + unit(random) * 4, 0.5 + unit(random) * 3));
    }
    for (int h = static_cast<int>(unit(random) * 9); h > 0; --h) {
      const Eigen::Vector2d corner(unit(random) * 8, unit(random) * 4);
      openings.emplace_back(corner, corner + Eigen::Vector2d(0.2 + unit(random) * 1.2, 0.2 + unit(random) * 1.2));
    }
    const Eigen::Rotation2Dd turn(unit(random) * M_PI);
    const double spacing_m = 0.01 + unit(random) * 0.07;
    std::normal_distribution<double> jitter(0.0, unit(random) * 0.03 + 1e-9);
    std::vector<Eigen::Vector2d> points;
    for (double u = 0; u < 13; u += spacing_m) {
      for (double v = 0; v < 8; v += spacing_m) {
        const Eigen::Vector2d point(u, v);
        bool inside = false;
        for (const auto& part : parts) inside = inside || part.contains(point);
        for (const auto& opening : openings) inside = inside && !opening.contains(point);
        if (inside) points.push_back(turn * point + Eigen::Vector2d(jitter(random), jitter(random)));
      }
    }
    for (const Polygon2& polygon : ConcaveHull(points, {})) {
      const std::string what = "trial " + std::to_string(trial);
      ExpectTiles(polygon, what + " hull");
      ExpectTiles(SimplifyPolygon(polygon, 0.03), what + " simplified");
    }
  }
}

}  // namespace
}  // namespace vantage::thermal_model
