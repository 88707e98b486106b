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
  // A zstd frame can be followed by more frames, skippable ones among them, that the decoder passes over: without
  // these two checks a one-point chunk could carry the message's whole 64 MiB.
  if (data.size() > ZSTD_compressBound(expected_size)) {
    throw CodecError(what + " data has " + std::to_string(data.size()) + " bytes, more than " +
                     std::to_string(expected_size) + " bytes of contents can compress to");
  }
  const std::size_t frame_size = ZSTD_findFrameCompressedSize(data.data(), data.size());
  if (!ZSTD_isError(frame_size) && frame_size != data.size()) {
    throw CodecError(what + " data holds more than one zstd frame (" + std::to_string(data.size() - frame_size) +
                     " bytes after the first)");
  }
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
