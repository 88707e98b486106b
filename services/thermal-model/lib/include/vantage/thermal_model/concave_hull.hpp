#pragma once

#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/plane.hpp"

namespace vantage::thermal_model {

struct ConcaveHullSettings {
  double cell_m = 0.05;         // the raster the projected points are binned into
  double closing_gap_m = 0.15;  // sampling gaps narrower than this are closed; openings wider stay holes
  double min_area_m2 = 0.25;    // patches smaller than this are dropped
  // Parts narrower than this are opened away (a morphological opening after the closing): slivers such as a row of a
  // neighbouring surface's points within the plane's inlier distance. 0 (the default) keeps everything; a value opens
  // by a square of half-width floor(min_width_m / (2 cell_m)) cells, removing parts up to 2r cells wide.
  double min_width_m = 0.0;
};

// The concave outline of points projected onto a plane (wall-climbing paper III.B): each connected patch becomes one
// polygon, its outer ring traced along the patch's boundary and every enclosed opening wider than closing_gap_m a
// hole; largest patch first. Rings are axis-aligned in the plane's (u, v) with their edges at the outermost points of
// the boundary cells (sub-cell; at the cell's side where the closing filled it) and are not yet simplified (see
// douglas_peucker.hpp).
std::vector<Polygon2> ConcaveHull(const std::vector<Eigen::Vector2d>& points, const ConcaveHullSettings& settings);

}  // namespace vantage::thermal_model
