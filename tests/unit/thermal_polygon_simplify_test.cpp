#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "thermal_polygon_shapes.hpp"
#include "vantage/thermal_model/douglas_peucker.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {
namespace {

// The ring's edges walked every `step_m`, each vertex pushed up to `noise_m` across its edge; the walk starts
// mid-edge so no input vertex sits on a corner by construction except the corners themselves.
std::vector<Eigen::Vector2d> DenseNoisyRing(const std::vector<Eigen::Vector2d>& corners, double step_m, double noise_m,
                                            unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(-noise_m, noise_m);
  std::vector<Eigen::Vector2d> ring;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d a = corners[i];
    const Eigen::Vector2d b = corners[(i + 1) % corners.size()];
    const Eigen::Vector2d along = (b - a).normalized();
    const Eigen::Vector2d across(-along.y(), along.x());
    const int steps = static_cast<int>(std::round((b - a).norm() / step_m));
    for (int k = 0; k < steps; ++k) {
      ring.push_back(a + (b - a) * k / steps + (k == 0 ? 0.0 : noise(random)) * across);
    }
  }
  std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(ring.size() / 8), ring.end());
  return ring;
}

double DistanceToRing(const Eigen::Vector2d& point, const std::vector<Eigen::Vector2d>& ring) {
  double nearest = INFINITY;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d a = ring[i];
    const Eigen::Vector2d ab = ring[(i + 1) % ring.size()] - a;
    const double t = std::clamp((point - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    nearest = std::min(nearest, (point - a - t * ab).norm());
  }
  return nearest;
}

TEST(DouglasPeucker, NoisyStraightEdgesLeaveTheCorners) {
  const std::vector<std::vector<Eigen::Vector2d>> shapes{test_shapes::Square().outline, test_shapes::LShape().outline,
                                                         test_shapes::WallWithWindowAndDoor().outline};
  for (unsigned seed = 1; seed <= 5; ++seed) {
    for (const auto& corners : shapes) {
      const auto ring = DenseNoisyRing(corners, 0.01, 0.01, seed);
      const auto simplified = SimplifyRing(ring, 0.03);
      EXPECT_EQ(simplified.size(), corners.size()) << "seed " << seed;
      EXPECT_GT(SignedArea(simplified), 0.0);
      for (const auto& vertex : simplified) {
        double nearest = INFINITY;
        for (const auto& corner : corners) nearest = std::min(nearest, (vertex - corner).norm());
        EXPECT_LT(nearest, 2 * 0.03);  // a corner cut by up to the tolerance
      }
      // Douglas–Peucker's promise: no dropped vertex farther than the tolerance from the result.
      for (const auto& vertex : ring) EXPECT_LE(DistanceToRing(vertex, simplified), 0.03 + 1e-12);
    }
  }
}

TEST(DouglasPeucker, KeepsOrientationAndThreeVertexes) {
  auto ring = DenseNoisyRing(test_shapes::Square().outline, 0.05, 0.0, 1);
  std::reverse(ring.begin(), ring.end());
  const auto simplified = SimplifyRing(ring, 0.03);
  EXPECT_EQ(simplified.size(), 4u);
  EXPECT_LT(SignedArea(simplified), 0.0);
  // A sliver far thinner than the tolerance still keeps three vertexes.
  const std::vector<Eigen::Vector2d> sliver{{0, 0}, {1, 0}, {2, 0.001}, {1, 0.002}, {0, 0.001}};
  EXPECT_GE(SimplifyRing(sliver, 0.03).size(), 3u);
}

TEST(DouglasPeucker, PolygonSimplifiesEveryRingAndDropsDegenerateHoles) {
  Polygon2 wall = test_shapes::WallWithWindowAndDoor();
  wall.outline = DenseNoisyRing(wall.outline, 0.02, 0.005, 3);
  auto hole = wall.holes[0];
  std::reverse(hole.begin(), hole.end());  // counter-clockwise for the dense walk, then back to clockwise
  hole = DenseNoisyRing(hole, 0.02, 0.005, 4);
  std::reverse(hole.begin(), hole.end());
  wall.holes = {hole, {{5, 2.5}, {5.01, 2.5}}};
  const Polygon2 simplified = SimplifyPolygon(wall, 0.03);
  EXPECT_EQ(simplified.outline.size(), 8u);
  ASSERT_EQ(simplified.holes.size(), 1u);
  EXPECT_EQ(simplified.holes[0].size(), 4u);
  EXPECT_LT(SignedArea(simplified.holes[0]), 0.0);
  EXPECT_NEAR(Area(simplified), test_shapes::kWallArea_m2, 0.3);
}

}  // namespace
}  // namespace vantage::thermal_model
