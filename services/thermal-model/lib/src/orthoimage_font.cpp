#include "orthoimage_font.hpp"

#include <array>
#include <cstdint>

namespace vantage::thermal_model {

namespace {

// Each glyph is five rows of three bits, the top row first and the left column the highest bit.
using Glyph = std::array<std::uint8_t, kGlyphHeight>;

const Glyph* GlyphOf(char character) {
  static constexpr std::array<Glyph, 10> kDigits = {{
      {0b111, 0b101, 0b101, 0b101, 0b111},  // 0
      {0b010, 0b110, 0b010, 0b010, 0b111},  // 1
      {0b111, 0b001, 0b111, 0b100, 0b111},  // 2
      {0b111, 0b001, 0b011, 0b001, 0b111},  // 3
      {0b101, 0b101, 0b111, 0b001, 0b001},  // 4
      {0b111, 0b100, 0b111, 0b001, 0b111},  // 5
      {0b111, 0b100, 0b111, 0b101, 0b111},  // 6
      {0b111, 0b001, 0b010, 0b010, 0b010},  // 7
      {0b111, 0b101, 0b111, 0b101, 0b111},  // 8
      {0b111, 0b101, 0b111, 0b001, 0b111},  // 9
  }};
  static constexpr Glyph kMinus = {0b000, 0b000, 0b111, 0b000, 0b000};
  static constexpr Glyph kPoint = {0b000, 0b000, 0b000, 0b000, 0b010};
  static constexpr Glyph kDegree = {0b010, 0b101, 0b010, 0b000, 0b000};
  static constexpr Glyph kCelsius = {0b011, 0b100, 0b100, 0b100, 0b011};
  if (character >= '0' && character <= '9') return &kDigits[static_cast<std::size_t>(character - '0')];
  switch (character) {
    case '-':
      return &kMinus;
    case '.':
      return &kPoint;
    case 'o':
      return &kDegree;
    case 'C':
      return &kCelsius;
    default:
      return nullptr;
  }
}

void FillSquare(RgbaImage& image, int x, int y, int size, Rgba colour) {
  for (int dy = 0; dy < size; ++dy) {
    for (int dx = 0; dx < size; ++dx) {
      const int px = x + dx;
      const int py = y + dy;
      if (px < 0 || py < 0 || px >= image.width_px || py >= image.height_px) continue;
      image.pixels[static_cast<std::size_t>(py) * static_cast<std::size_t>(image.width_px) +
                   static_cast<std::size_t>(px)] = colour;
    }
  }
}

}  // namespace

int TextWidthPx(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale;
}

void DrawText(RgbaImage& image, int x, int y, std::string_view text, int scale, Rgba colour) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const Glyph* glyph = GlyphOf(text[i]);
    if (glyph == nullptr) continue;
    const int left = x + static_cast<int>(i) * kGlyphAdvance * scale;
    for (int row = 0; row < kGlyphHeight; ++row) {
      for (int column = 0; column < kGlyphWidth; ++column) {
        if (((*glyph)[static_cast<std::size_t>(row)] >> (kGlyphWidth - 1 - column) & 1U) == 0) continue;
        FillSquare(image, left + column * scale, y + row * scale, scale, colour);
      }
    }
  }
}

}  // namespace vantage::thermal_model
