#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

// Analytic shapes of the polygon tests and points sampled on them.
namespace vantage::thermal_model::test_shapes {

inline Polygon2 Square() { return {{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}}; }

// A 4 × 4 m square less its upper-right 2 × 2 m quarter: area 12 m², centroid (5/3, 5/3).
inline Polygon2 LShape() { return {{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}, {}}; }

// A 6 × 3 m wall with a 1.5 × 1.2 m window (a hole) and a 0.9 × 2.1 m door (a notch in the bottom edge):
// 18 − 1.8 − 1.89 = 14.31 m².
inline Polygon2 WallWithWindowAndDoor() {
  return {{{0, 0}, {4, 0}, {4, 2.1}, {4.9, 2.1}, {4.9, 0}, {6, 0}, {6, 3}, {0, 3}},
          {{{1, 1}, {1, 2.2}, {2.5, 2.2}, {2.5, 1}}}};
}
inline constexpr double kWallArea_m2 = 14.31;

// A grid of points `spacing_m` apart over the shape (its edges included), each moved by up to `jitter_m` in u and v.
inline std::vector<Eigen::Vector2d> SamplePoints(const Polygon2& shape, double spacing_m, double jitter_m = 0.0,
                                                 unsigned seed = 7) {
  Eigen::Vector2d low = shape.outline.front();
  Eigen::Vector2d high = low;
  for (const auto& vertex : shape.outline) {
    low = low.cwiseMin(vertex);
    high = high.cwiseMax(vertex);
  }
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-jitter_m, jitter_m);
  std::vector<Eigen::Vector2d> points;
  const auto nudge = Eigen::Vector2d(1e-7, 1e-7);  // grid points on an edge count as inside
  for (double u = low.x(); u <= high.x() + 1e-9; u += spacing_m) {
    for (double v = low.y(); v <= high.y() + 1e-9; v += spacing_m) {
      const Eigen::Vector2d point(u, v);
      const bool inside = Contains(shape, point) || Contains(shape, point + nudge) || Contains(shape, point - nudge) ||
                          Contains(shape, point + Eigen::Vector2d(nudge.x(), -nudge.y())) ||
                          Contains(shape, point - Eigen::Vector2d(nudge.x(), -nudge.y()));
      if (inside) points.push_back(point + Eigen::Vector2d(jitter(random), jitter(random)));
    }
  }
  return points;
}

inline double Perimeter(const Polygon2& polygon) {
  double length = 0.0;
  const auto ring_length = [&](const std::vector<Eigen::Vector2d>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) length += (ring[(i + 1) % ring.size()] - ring[i]).norm();
  };
  ring_length(polygon.outline);
  for (const auto& hole : polygon.holes) ring_length(hole);
  return length;
}

}  // namespace vantage::thermal_model::test_shapes
