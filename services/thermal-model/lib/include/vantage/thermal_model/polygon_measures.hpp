#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/plane.hpp"

namespace vantage::thermal_model {

// Positive for a counter-clockwise ring.
double SignedArea(const std::vector<Eigen::Vector2d>& ring);
// The outer ring's area less the holes'.
double Area(const Polygon2& polygon);
// The area centroid of the polygon with its holes removed.
Eigen::Vector2d AreaCentroid(const Polygon2& polygon);
// Inside the outer ring and outside every hole.
bool Contains(const Polygon2& polygon, const Eigen::Vector2d& point);
// Triangles of the polygon with its holes (ear clipping after bridging each hole to the outer ring), as a flat index
// list over the outline's vertexes then each hole's in order, three per triangle, counter-clockwise.
std::vector<std::uint32_t> Triangulate(const Polygon2& polygon);

}  // namespace vantage::thermal_model
