#include "vantage/thermal_model/orthoimage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "orthoimage_font.hpp"
#include "vantage/geometry/settings_check.hpp"

namespace vantage::thermal_model {

namespace {

// Anchors of an inferno-like ramp, evenly spaced in t: dark and cold to bright and warm, monotonic in lightness so
// a thermogram reads the same in grey.
constexpr std::array<std::array<double, 3>, 9> kRamp = {{
    {0, 0, 4},
    {31, 12, 72},
    {85, 15, 109},
    {136, 34, 106},
    {186, 54, 85},
    {227, 89, 51},
    {249, 140, 10},
    {249, 201, 50},
    {252, 255, 164},
}};

constexpr Rgba kBackground = {255, 255, 255, 255};
constexpr Rgba kInk = {0, 0, 0, 255};
constexpr int kMarginPx = 6;
constexpr int kBarWidthPx = 12;
constexpr int kTickPx = 4;

std::uint8_t Channel(double value) { return static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L)); }

// 1, 2 or 5 times a power of ten, the smallest not below `raw`.
double NiceStep(double raw) {
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double factor : {1.0, 2.0, 5.0}) {
    if (factor * power >= raw - 1e-12) return factor * power;
  }
  return 10.0 * power;
}

std::vector<double> Ticks(double min_c, double max_c) {
  const double step = NiceStep(std::max((max_c - min_c) / 5.0, 1e-3));
  std::vector<double> ticks;
  for (double tick = std::ceil(min_c / step - 1e-9) * step; tick <= max_c + 1e-9 * step; tick += step) {
    ticks.push_back(std::abs(tick) < 1e-9 * step ? 0.0 : tick);
  }
  return ticks;
}

std::string TickLabel(double tick_c, double step_c) {
  char text[32];
  std::snprintf(text, sizeof text, step_c >= 1.0 ? "%.0foC" : "%.1foC", tick_c);
  return text;
}

void Set(RgbaImage& image, int x, int y, Rgba colour) {
  if (x < 0 || y < 0 || x >= image.width_px || y >= image.height_px) return;
  image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width_px) + static_cast<std::size_t>(x)] =
      colour;
}

void DrawMap(const PlaneThermalMap& map, const ColourScale& scale, const OrthoimageSettings& settings,
             RgbaImage& image) {
  const int ppc = settings.pixels_per_cell;
  const double span = scale.max_c - scale.min_c;
  for (int row = 0; row < map.rows; ++row) {
    for (int column = 0; column < map.columns; ++column) {
      const std::size_t index = map.Index(column, row);
      const Rgba colour =
          map.Sensed(index) ? ThermalColour((map.cells[index].mean_c - scale.min_c) / span) : settings.no_data;
      const int top = (map.rows - 1 - row) * ppc;
      for (int dy = 0; dy < ppc; ++dy) {
        for (int dx = 0; dx < ppc; ++dx) Set(image, column * ppc + dx, top + dy, colour);
      }
    }
  }
}

void DrawLegend(const ColourScale& scale, const OrthoimageSettings& settings, Orthoimage& out) {
  RgbaImage& image = out.image;
  for (int y = 0; y < image.height_px; ++y) {
    for (int x = out.map_width_px; x < image.width_px; ++x) Set(image, x, y, kBackground);
  }
  const int span_px = std::max(1, out.bar_bottom_px - out.bar_top_px);
  for (int y = out.bar_top_px; y <= out.bar_bottom_px; ++y) {
    const Rgba colour = ThermalColour(static_cast<double>(out.bar_bottom_px - y) / span_px);
    for (int x = 0; x < kBarWidthPx; ++x) Set(image, out.bar_x_px + x, y, colour);
  }
  const double step = scale.ticks_c.size() > 1 ? scale.ticks_c[1] - scale.ticks_c[0] : 1.0;
  const int font_height = kGlyphHeight * settings.font_scale;
  for (double tick : scale.ticks_c) {
    const double t = (tick - scale.min_c) / (scale.max_c - scale.min_c);
    const int y = out.bar_bottom_px - static_cast<int>(std::lround(t * span_px));
    const int tick_left = out.bar_x_px + kBarWidthPx;
    for (int x = 0; x < kTickPx; ++x) Set(image, tick_left + x, y, kInk);
    DrawText(image, tick_left + kTickPx + 2, y - font_height / 2, TickLabel(tick, step), settings.font_scale, kInk);
  }
}

}  // namespace

Rgba ThermalColour(double t) {
  const double clamped = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const double at = clamped * static_cast<double>(kRamp.size() - 1);
  const std::size_t low = std::min(static_cast<std::size_t>(at), kRamp.size() - 2);
  const double fraction = at - static_cast<double>(low);
  Rgba colour;
  colour.r = Channel(kRamp[low][0] + fraction * (kRamp[low + 1][0] - kRamp[low][0]));
  colour.g = Channel(kRamp[low][1] + fraction * (kRamp[low + 1][1] - kRamp[low][1]));
  colour.b = Channel(kRamp[low][2] + fraction * (kRamp[low + 1][2] - kRamp[low][2]));
  return colour;
}

std::optional<std::string> OrthoimageSettings::Validate() const {
  SettingsCheck check;
  check.Count("pixels_per_cell", static_cast<std::uint64_t>(std::max(pixels_per_cell, 0)), 1, 64, "px")
      .Count("legend_width_px", static_cast<std::uint64_t>(std::max(legend_width_px, 0)), 30, 1000, "px")
      .Count("min_height_px", static_cast<std::uint64_t>(std::max(min_height_px, 0)), 40, 10'000, "px")
      .Count("font_scale", static_cast<std::uint64_t>(std::max(font_scale, 0)), 1, 8, "px")
      .Require(std::isnan(scale_min_c) == std::isnan(scale_max_c),
               "scale_min_c and scale_max_c must both be set or both be NaN")
      .Require(std::isnan(scale_min_c) || scale_min_c < scale_max_c, "scale_min_c must be below scale_max_c");
  return check.error();
}

ColourScale ChooseColourScale(const PlaneThermalMap& map, const OrthoimageSettings& settings) {
  ColourScale scale;
  if (!std::isnan(settings.scale_min_c) && !std::isnan(settings.scale_max_c)) {
    scale.min_c = settings.scale_min_c;
    scale.max_c = settings.scale_max_c;
    scale.ticks_c = Ticks(scale.min_c, scale.max_c);
    return scale;
  }
  std::vector<float> temperatures;
  for (std::size_t index = 0; index < map.cells.size(); ++index) {
    if (map.Sensed(index)) temperatures.push_back(map.cells[index].mean_c);
  }
  double low = 15.0;
  double high = 25.0;
  if (!temperatures.empty()) {
    std::sort(temperatures.begin(), temperatures.end());
    const auto at = [&](double q) {
      return temperatures[static_cast<std::size_t>(q * static_cast<double>(temperatures.size() - 1))];
    };
    low = at(0.02);
    high = at(0.98);
  }
  if (high - low < 1.0) {
    const double middle = 0.5 * (low + high);
    low = middle - 0.5;
    high = middle + 0.5;
  }
  const double step = NiceStep((high - low) / 5.0);
  scale.min_c = std::floor(low / step) * step;
  scale.max_c = std::ceil(high / step) * step;
  scale.ticks_c = Ticks(scale.min_c, scale.max_c);
  return scale;
}

Orthoimage RenderOrthoimage(const PlaneThermalMap& map, const OrthoimageSettings& settings) {
  Orthoimage out;
  out.scale = ChooseColourScale(map, settings);
  out.map_width_px = map.columns * settings.pixels_per_cell;
  out.map_height_px = map.rows * settings.pixels_per_cell;
  const double step = out.scale.ticks_c.size() > 1 ? out.scale.ticks_c[1] - out.scale.ticks_c[0] : 1.0;
  int label_width = 0;
  for (double tick : out.scale.ticks_c) {
    label_width = std::max(label_width, TextWidthPx(TickLabel(tick, step), settings.font_scale));
  }
  const int legend_width = std::max(settings.legend_width_px, 2 * kMarginPx + kBarWidthPx + kTickPx + 2 + label_width);
  out.image.width_px = out.map_width_px + legend_width;
  out.image.height_px = std::max(out.map_height_px, settings.min_height_px);
  out.image.pixels.assign(static_cast<std::size_t>(out.image.width_px) * static_cast<std::size_t>(out.image.height_px),
                          settings.no_data);
  const int font_height = kGlyphHeight * settings.font_scale;
  out.bar_x_px = out.map_width_px + kMarginPx;
  out.bar_top_px = kMarginPx + font_height / 2;
  out.bar_bottom_px = out.image.height_px - 1 - kMarginPx - font_height / 2;
  DrawMap(map, out.scale, settings, out.image);
  DrawLegend(out.scale, settings, out);
  return out;
}

}  // namespace vantage::thermal_model
