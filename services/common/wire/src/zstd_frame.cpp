#include "zstd_frame.hpp"

#include <zstd.h>

#include "vantage/wire/codec.hpp"

namespace vantage {

std::string CompressFrame(const std::string& raw, int level, const std::string& what) {
  std::string out(ZSTD_compressBound(raw.size()), '\0');
  const std::size_t size = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), level);
  if (ZSTD_isError(size)) throw CodecError(what + " compression failed: " + ZSTD_getErrorName(size));
  out.resize(size);
  return out;
}

std::string DecompressFrame(const std::string& data, std::size_t expected_size, const std::string& what) {
  const unsigned long long declared = ZSTD_getFrameContentSize(data.data(), data.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) throw CodecError(what + " data is not a zstd frame (corrupt or truncated)");
  if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != expected_size) {
    throw CodecError(what + " holds " + std::to_string(declared) + " bytes, but what its counts describe needs " +
                     std::to_string(expected_size));
  }
  std::string raw(expected_size, '\0');
  const std::size_t size = ZSTD_decompress(raw.data(), raw.size(), data.data(), data.size());
  if (ZSTD_isError(size)) throw CodecError(what + " data is truncated or corrupt: " + ZSTD_getErrorName(size));
  if (size != expected_size) {
    throw CodecError(what + " data decompresses to " + std::to_string(size) + " bytes, expected " +
                     std::to_string(expected_size));
  }
  return raw;
}

}  // namespace vantage
