#pragma once

#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/plane.hpp"

namespace vantage::thermal_model {

// Douglas–Peucker on a closed ring: the fewest vertexes such that no dropped vertex is farther than tolerance_m
// from the simplified ring, then tidied so that vertexes left beside corners or on straight runs (where noise chose
// the split) slide to the corner or go, the tolerance still holding. Keeps at least three vertexes and the ring's
// orientation.
std::vector<Eigen::Vector2d> SimplifyRing(const std::vector<Eigen::Vector2d>& ring, double tolerance_m);
// Every ring of the polygon; holes that shrink below three vertexes are dropped.
Polygon2 SimplifyPolygon(const Polygon2& polygon, double tolerance_m);

}  // namespace vantage::thermal_model
