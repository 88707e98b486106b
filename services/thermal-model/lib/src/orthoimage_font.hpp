#pragma once

#include <string_view>

#include "vantage/thermal_model/orthoimage.hpp"

namespace vantage::thermal_model {

// A 3 × 5 bitmap font of the characters a temperature label needs: "0-9", '-', '.', 'C' and '°' (written 'o').
inline constexpr int kGlyphWidth = 3;
inline constexpr int kGlyphHeight = 5;
inline constexpr int kGlyphAdvance = 4;  // one blank column between characters

// The width in pixels of `text` drawn at `scale`.
int TextWidthPx(std::string_view text, int scale);
// Draws `text` with its top-left corner at (x, y), each font pixel a scale × scale square; characters without a glyph
// are left blank and pixels outside the image clipped.
void DrawText(RgbaImage& image, int x, int y, std::string_view text, int scale, Rgba colour);

}  // namespace vantage::thermal_model
