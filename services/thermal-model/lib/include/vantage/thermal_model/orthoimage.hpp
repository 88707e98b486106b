#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "vantage/thermal_model/thermal_voxel_model.hpp"

namespace vantage::thermal_model {

// 8-bit RGBA, row-major from the top-left pixel.
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};
struct RgbaImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<Rgba> pixels;

  Rgba At(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_px) + static_cast<std::size_t>(x)];
  }
};

// An inferno-like perceptual ramp (dark purple → red → yellow), t in [0, 1] clamped.
Rgba ThermalColour(double t);

struct OrthoimageSettings {
  int pixels_per_cell = 4;  // each voxel becomes a square of this many pixels
  // The colour scale's range; when either is NaN, both come from the plane's 2nd and 98th percentile widened to
  // whole ticks.
  double scale_min_c = std::numeric_limits<double>::quiet_NaN();
  double scale_max_c = std::numeric_limits<double>::quiet_NaN();
  Rgba no_data = {128, 128, 128, 0};  // outside the polygon or unsensed: transparent
  int legend_width_px = 70;           // the colour bar and its labels, right of the map
  int min_height_px = 160;            // room for the colour bar on a small plane
  int font_scale = 2;                 // the 3 × 5 digit font's pixels per font pixel

  std::optional<std::string> Validate() const;
};

// The colour scale an orthoimage used, with its tick values in °C.
struct ColourScale {
  double min_c = 0.0;
  double max_c = 1.0;
  std::vector<double> ticks_c;
};

// A thermal orthoimage of one plane (MoPATD's thermal model seen straight on): the voxel raster upright (walls: up is
// +v), each pixel the voxel's temperature through ThermalColour, pixels without data `no_data`, and on the right a
// vertical colour bar with tick labels in °C. The map's pixel (x, y) shows cell (x / pixels_per_cell,
// rows − 1 − y / pixels_per_cell) for y below the map's height.
struct Orthoimage {
  RgbaImage image;
  ColourScale scale;
  int map_width_px = 0;
  int map_height_px = 0;
  int bar_x_px = 0;  // the colour bar's left column; it spans bar_top_px (max_c) to bar_bottom_px (min_c)
  int bar_top_px = 0;
  int bar_bottom_px = 0;
};
Orthoimage RenderOrthoimage(const PlaneThermalMap& map, const OrthoimageSettings& settings);

// The scale RenderOrthoimage picks: the settings' range or the plane's percentiles widened to ticks of 1, 2 or 5·10^k.
ColourScale ChooseColourScale(const PlaneThermalMap& map, const OrthoimageSettings& settings);

}  // namespace vantage::thermal_model
