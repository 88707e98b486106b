#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include <png.h>

#include "thermal_voxels_synthetic.hpp"
#include "vantage/thermal_model/orthoimage.hpp"
#include "vantage/thermal_model/png_writer.hpp"

namespace vantage::thermal_model {
namespace {

// A 2 m × 1 m wall (50 cm of it unseen) 18 °C below half its height and 24 °C above, rendered on a 16 .. 26 °C scale.
struct Rendered {
  PlaneThermalMap map;
  OrthoimageSettings settings;
  Orthoimage ortho;
};

Rendered RenderTwoToneWall() {
  const Plane wall = synthetic::WallAtX(1, 0.0, 0.0, 2.0, 1.0);
  ThermalVoxelModel model;
  model.SetPlanes({wall});
  synthetic::SampleSpec spec;
  spec.noise_k = 0.0;
  spec.coverage_max_u_m = 0.5;  // u runs from −1 to 1 m across the wall
  model.AddScan(1, synthetic::SamplePlane(
                       wall, [](const Eigen::Vector3d& p) { return p.z() > 0.5 ? 24.0 : 18.0; }, spec));
  Rendered rendered{model.Maps().front(), {}, {}};
  rendered.settings.scale_min_c = 16.0;
  rendered.settings.scale_max_c = 26.0;
  rendered.ortho = RenderOrthoimage(rendered.map, rendered.settings);
  return rendered;
}

double Luminance(Rgba colour) { return 0.2126 * colour.r + 0.7152 * colour.g + 0.0722 * colour.b; }

TEST(ThermalOrthoimage, TheRampIsPerceptuallyOrdered) {
  double previous = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const double luminance = Luminance(ThermalColour(i / 100.0));
    EXPECT_GT(luminance, previous - 1e-9);
    previous = luminance;
  }
  EXPECT_EQ(ThermalColour(-3.0), ThermalColour(0.0));
  EXPECT_EQ(ThermalColour(7.0), ThermalColour(1.0));
}

TEST(ThermalOrthoimage, PngDecodesToTheUprightMapAndItsLegend) {
  const Rendered rendered = RenderTwoToneWall();
  const std::vector<std::uint8_t> png = EncodePng(rendered.ortho.image);
  ASSERT_FALSE(png.empty());
  const std::optional<RgbaImage> decoded = DecodePng(png);
  ASSERT_TRUE(decoded);
  const int ppc = rendered.settings.pixels_per_cell;
  EXPECT_EQ(rendered.map.columns, 40);
  EXPECT_EQ(rendered.map.rows, 20);
  EXPECT_EQ(decoded->width_px, 40 * ppc + rendered.ortho.image.width_px - rendered.ortho.map_width_px);
  EXPECT_GE(decoded->width_px, 40 * ppc + rendered.settings.legend_width_px);
  EXPECT_EQ(decoded->height_px, std::max(20 * ppc, rendered.settings.min_height_px));
  // Upright: the warm half at the top of the image, the cold at the bottom (u = −0.5 m: column 10).
  const int x = 10 * ppc + 1;
  EXPECT_EQ(decoded->At(x, 2 * ppc), ThermalColour((24.0 - 16.0) / 10.0));
  EXPECT_EQ(decoded->At(x, 17 * ppc), ThermalColour((18.0 - 16.0) / 10.0));
  // The unseen part of the wall is transparent.
  EXPECT_EQ(decoded->At(35 * ppc, 10 * ppc).a, 0);
  // The colour bar runs from the scale's top to its bottom colour.
  const Orthoimage& ortho = rendered.ortho;
  EXPECT_EQ(decoded->At(ortho.bar_x_px + 3, ortho.bar_top_px), ThermalColour(1.0));
  EXPECT_EQ(decoded->At(ortho.bar_x_px + 3, ortho.bar_bottom_px), ThermalColour(0.0));
  // Ticks every 2 K from 16 to 26 °C, each with a label in black beside the bar.
  ASSERT_EQ(ortho.scale.ticks_c.size(), 6u);
  EXPECT_DOUBLE_EQ(ortho.scale.ticks_c.front(), 16.0);
  EXPECT_DOUBLE_EQ(ortho.scale.ticks_c.back(), 26.0);
  const Rgba ink{0, 0, 0, 255};
  const int span_px = ortho.bar_bottom_px - ortho.bar_top_px;
  for (double tick : ortho.scale.ticks_c) {
    const int y = ortho.bar_bottom_px - static_cast<int>(std::lround((tick - 16.0) / 10.0 * span_px));
    int ink_pixels = 0;
    for (int dy = -5; dy <= 5; ++dy) {
      for (int px = ortho.bar_x_px + 18; px < decoded->width_px; ++px) ink_pixels += decoded->At(px, y + dy) == ink;
    }
    EXPECT_GT(ink_pixels, 40) << "no label at " << tick << " °C";
  }
}

TEST(ThermalOrthoimage, TheAutomaticScaleCoversThePlaneInWholeTicks) {
  const Rendered rendered = RenderTwoToneWall();
  const ColourScale scale = ChooseColourScale(rendered.map, OrthoimageSettings{});
  EXPECT_LE(scale.min_c, 18.0);
  EXPECT_GE(scale.max_c, 24.0);
  EXPECT_GT(scale.min_c, 15.0);
  EXPECT_LT(scale.max_c, 27.0);
  EXPECT_GE(scale.ticks_c.size(), 3u);
}

TEST(ThermalOrthoimage, WritesAFileLibpngReadsBack) {
  const Rendered rendered = RenderTwoToneWall();
  const std::string path = ::testing::TempDir() + "/thermal_orthoimage_test.png";
  ASSERT_FALSE(WritePng(rendered.ortho.image, path));
  std::ifstream file(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::optional<RgbaImage> decoded = DecodePng(bytes);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->pixels, rendered.ortho.image.pixels);
  std::remove(path.c_str());
  EXPECT_FALSE(DecodePng({1, 2, 3}));
  EXPECT_TRUE(WritePng(rendered.ortho.image, "/nonexistent-dir/x.png"));
}

// Decoded by libpng itself (its simplified API), not by the library's own reader, so an encoder bug cannot cancel out.
std::optional<RgbaImage> DecodeWithLibpng(const std::vector<std::uint8_t>& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0) return std::nullopt;
  image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> buffer(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr) == 0) return std::nullopt;
  RgbaImage decoded;
  decoded.width_px = static_cast<int>(image.width);
  decoded.height_px = static_cast<int>(image.height);
  for (std::size_t i = 0; i + 3 < buffer.size(); i += 4)
    decoded.pixels.push_back({buffer[i], buffer[i + 1], buffer[i + 2], buffer[i + 3]});
  return decoded;
}

TEST(ThermalOrthoimage, AHotSpotIsWhereItIsInTheColourTheLegendGivesItsTemperature) {
  // A 4 × 2.5 m wall at 18 °C with a 40 °C spot 0.3 m square centred 1.1 m along it and 1.7 m up, on 15 .. 45 °C.
  const Plane wall = synthetic::WallAtX(1, 0.0, 0.0, 4.0, 2.5);
  const Eigen::Vector3d spot(0.0, 1.1, 1.7);
  ThermalVoxelModel model;
  model.SetPlanes({wall});
  synthetic::SampleSpec spec;
  spec.noise_k = 0.0;
  model.AddScan(1, synthetic::SamplePlane(
                       wall,
                       [&](const Eigen::Vector3d& p) {
                         return std::abs(p.y() - spot.y()) < 0.15 && std::abs(p.z() - spot.z()) < 0.15 ? 40.0 : 18.0;
                       },
                       spec));
  const PlaneThermalMap& map = model.Maps().front();
  OrthoimageSettings settings;
  settings.scale_min_c = 15.0;
  settings.scale_max_c = 45.0;
  const Orthoimage ortho = RenderOrthoimage(map, settings);
  const std::optional<RgbaImage> png = DecodeWithLibpng(EncodePng(ortho.image));
  ASSERT_TRUE(png);
  const int ppc = settings.pixels_per_cell;
  EXPECT_EQ(png->width_px, map.columns * ppc + ortho.image.width_px - ortho.map_width_px);
  EXPECT_GE(png->width_px, map.columns * ppc + settings.legend_width_px);
  EXPECT_EQ(png->height_px, std::max(map.rows * ppc, settings.min_height_px));
  EXPECT_EQ(png->pixels, ortho.image.pixels);

  // The spot's pixel: its frame coordinates, u to the right, v up from the image's bottom row of cells.
  const auto pixel_of = [&](const Eigen::Vector3d& point) {
    const Eigen::Vector2d uv = ProjectOntoPlane({point}, map.frame).front() - map.min_uv;
    return Eigen::Vector2i(static_cast<int>(uv.x() / map.cell_m * ppc),
                           static_cast<int>((map.rows - uv.y() / map.cell_m) * ppc));
  };
  const Eigen::Vector2i hot = pixel_of(spot);
  const Rgba hot_colour = ThermalColour((40.0 - 15.0) / 30.0);
  EXPECT_EQ(png->At(hot.x(), hot.y()), hot_colour);
  // 0.5 m to either side and above: the wall's own colour, so the spot is not mirrored or flipped.
  const Rgba wall_colour = ThermalColour((18.0 - 15.0) / 30.0);
  for (const Eigen::Vector3d& away :
       {Eigen::Vector3d(spot + Eigen::Vector3d(0, 0.5, 0)), Eigen::Vector3d(spot - Eigen::Vector3d(0, 0.5, 0)),
        Eigen::Vector3d(spot + Eigen::Vector3d(0, 0, 0.5))}) {
    const Eigen::Vector2i p = pixel_of(away);
    EXPECT_EQ(png->At(p.x(), p.y()), wall_colour) << away.transpose();
  }
  // Mirrored across the wall's middle, the spot would be at y = 2.9 m: plain wall there.
  const Eigen::Vector2i mirrored = pixel_of({0.0, 2.9, 1.7});
  EXPECT_EQ(png->At(mirrored.x(), mirrored.y()), wall_colour);

  // Reading the legend: the bar's colour at 40 °C (5/6 of the way up) is the spot's, its ends the scale's ends.
  const int bar_x = ortho.bar_x_px + 3;
  const int span_px = ortho.bar_bottom_px - ortho.bar_top_px;
  const int at_40_px = ortho.bar_bottom_px - static_cast<int>(std::lround(25.0 / 30.0 * span_px));
  const Rgba legend_40 = png->At(bar_x, at_40_px);
  EXPECT_NEAR(legend_40.r, hot_colour.r, 6);
  EXPECT_NEAR(legend_40.g, hot_colour.g, 6);
  EXPECT_NEAR(legend_40.b, hot_colour.b, 6);
  EXPECT_EQ(png->At(bar_x, ortho.bar_top_px), ThermalColour(1.0));
  EXPECT_EQ(png->At(bar_x, ortho.bar_bottom_px), ThermalColour(0.0));
  ASSERT_FALSE(ortho.scale.ticks_c.empty());
  EXPECT_GE(ortho.scale.ticks_c.front(), 15.0);
  EXPECT_LE(ortho.scale.ticks_c.back(), 45.0);
}

TEST(ThermalOrthoimage, SettingsAreChecked) {
  EXPECT_FALSE(OrthoimageSettings{}.Validate());
  OrthoimageSettings bad;
  bad.scale_min_c = 20.0;
  EXPECT_TRUE(bad.Validate());
  bad.scale_max_c = 10.0;
  EXPECT_TRUE(bad.Validate());
  bad = {};
  bad.pixels_per_cell = 0;
  EXPECT_TRUE(bad.Validate());
}

}  // namespace
}  // namespace vantage::thermal_model
