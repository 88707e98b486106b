#pragma once

#include "sim/worlds/world.hpp"
#include "vantage/geometry/scanner_defaults.hpp"

namespace vantage::eval {

// Where the visible surface is seen from: a dense grid of reachable, clear base positions with the scanner on its
// mast, its full field of view and range (the TLS defaults of DESIGN §5).
struct VisibilitySettings {
  double viewpoint_spacing_m = 1.0;  // at most one viewpoint per spacing × spacing cell of reachable floor
  double scanner_height_m = kDefaultScannerHeightM;
  double floor_z_m = 0.0;  // the worlds' floors are at z = 0
  double fov_min_deg = -60.0;
  double fov_max_deg = 90.0;
  double min_range_m = 0.6;
  double max_range_m = 70.0;
  // A sample is seen when the ray towards it first hits the surface within this distance of the sample.
  double hit_tolerance_m = 0.01;
  sim::Footprint footprint;
};

}  // namespace vantage::eval
