#include "vantage/thermal_model/polygon_measures.hpp"

#include <cmath>
#include <cstddef>

namespace vantage::thermal_model {

namespace {

// The ring's signed area and its first moments (∫x dA, ∫y dA), by the shoelace sums.
struct RingMoments {
  double area = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
};

RingMoments Moments(const std::vector<Eigen::Vector2d>& ring) {
  RingMoments moments;
  const std::size_t n = ring.size();
  if (n < 3) return moments;
  // Relative to the first vertex, so rings far from the frame's origin lose no precision.
  const Eigen::Vector2d base = ring[0];
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = ring[i] - base;
    const Eigen::Vector2d b = ring[(i + 1) % n] - base;
    const double cross = a.x() * b.y() - b.x() * a.y();
    moments.area += cross / 2.0;
    moments.moment += cross * (a + b) / 6.0;
  }
  moments.moment += moments.area * base;
  return moments;
}

// Even-odd test against one ring (points exactly on an edge fall on either side).
bool InsideRing(const std::vector<Eigen::Vector2d>& ring, const Eigen::Vector2d& point) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[j];
    if ((a.y() > point.y()) != (b.y() > point.y())) {
      const double x = a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (point.x() < x) inside = !inside;
    }
  }
  return inside;
}

}  // namespace

double SignedArea(const std::vector<Eigen::Vector2d>& ring) { return Moments(ring).area; }

double Area(const Polygon2& polygon) {
  double area = std::abs(SignedArea(polygon.outline));
  for (const auto& hole : polygon.holes) area -= std::abs(SignedArea(hole));
  return area;
}

Eigen::Vector2d AreaCentroid(const Polygon2& polygon) {
  // Orientation-independent: the outline adds, every hole subtracts.
  RingMoments outer = Moments(polygon.outline);
  const double sign = outer.area < 0.0 ? -1.0 : 1.0;
  double area = sign * outer.area;
  Eigen::Vector2d moment = sign * outer.moment;
  for (const auto& hole : polygon.holes) {
    const RingMoments inner = Moments(hole);
    const double hole_sign = inner.area < 0.0 ? -1.0 : 1.0;
    area -= hole_sign * inner.area;
    moment -= hole_sign * inner.moment;
  }
  if (area <= 0.0) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& vertex : polygon.outline) mean += vertex;
    return polygon.outline.empty() ? mean : Eigen::Vector2d(mean / static_cast<double>(polygon.outline.size()));
  }
  return moment / area;
}

bool Contains(const Polygon2& polygon, const Eigen::Vector2d& point) {
  if (polygon.outline.size() < 3 || !InsideRing(polygon.outline, point)) return false;
  for (const auto& hole : polygon.holes) {
    if (hole.size() >= 3 && InsideRing(hole, point)) return false;
  }
  return true;
}

}  // namespace vantage::thermal_model
