#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vantage/thermal_model/orthoimage.hpp"

namespace vantage::thermal_model {

// An image as PNG (8-bit RGBA, through libpng). Empty on failure.
std::vector<std::uint8_t> EncodePng(const RgbaImage& image);
// Writes EncodePng to `path`; the error when it could not.
std::optional<std::string> WritePng(const RgbaImage& image, const std::string& path);
// A PNG read back as 8-bit RGBA (palette, grey and 16-bit expanded); nullopt when it is not a readable PNG. For the
// tests and for anyone checking a written orthoimage.
std::optional<RgbaImage> DecodePng(const std::vector<std::uint8_t>& bytes);

}  // namespace vantage::thermal_model
