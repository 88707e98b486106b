#include "vantage/thermal_model/png_writer.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>

#include <png.h>

namespace vantage::thermal_model {

// libpng's simplified API (png_image, 1.6+): no setjmp error handling to get right, and RGBA in and out.
std::vector<std::uint8_t> EncodePng(const RgbaImage& image) {
  const std::size_t expected = static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
  if (image.width_px <= 0 || image.height_px <= 0 || image.pixels.size() != expected) return {};
  png_image header;
  std::memset(&header, 0, sizeof header);
  header.version = PNG_IMAGE_VERSION;
  header.width = static_cast<png_uint_32>(image.width_px);
  header.height = static_cast<png_uint_32>(image.height_px);
  header.format = PNG_FORMAT_RGBA;
  static_assert(sizeof(Rgba) == 4, "Rgba must be four packed bytes");
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&header, nullptr, &size, 0, image.pixels.data(), 0, nullptr)) return {};
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&header, bytes.data(), &size, 0, image.pixels.data(), 0, nullptr)) return {};
  bytes.resize(size);
  return bytes;
}

std::optional<std::string> WritePng(const RgbaImage& image, const std::string& path) {
  const std::vector<std::uint8_t> bytes = EncodePng(image);
  if (bytes.empty())
    return std::string("could not encode a ") + std::to_string(image.width_px) + " x " +
           std::to_string(image.height_px) + " image as PNG";
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) return "could not write " + path;
  return std::nullopt;
}

std::optional<RgbaImage> DecodePng(const std::vector<std::uint8_t>& bytes) {
  png_image header;
  std::memset(&header, 0, sizeof header);
  header.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&header, bytes.data(), bytes.size())) return std::nullopt;
  header.format = PNG_FORMAT_RGBA;
  RgbaImage image;
  image.width_px = static_cast<int>(header.width);
  image.height_px = static_cast<int>(header.height);
  image.pixels.resize(static_cast<std::size_t>(header.width) * header.height);
  if (!png_image_finish_read(&header, nullptr, image.pixels.data(), 0, nullptr)) {
    png_image_free(&header);
    return std::nullopt;
  }
  return image;
}

}  // namespace vantage::thermal_model
