// UnpackCloud on a chunk built from the input: the header fields first, then the data, compressed by the harness
// when the flag says so (so the fuzzer also reaches the decoding of well-formed frames) and with a matching CRC.
#include "fuzz_bytes.hpp"
#include "vantage/wire/codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vantage::fuzz::Bytes bytes(data, size);
  const auto flags = bytes.Take<std::uint8_t>();
  vantage::v1::PackedCloud packed;
  packed.set_encoding(static_cast<vantage::v1::PackedCloud::Encoding>(flags & 3u));
  packed.set_has_intensity((flags & 4u) != 0);
  packed.set_point_count(bytes.Take<std::uint16_t>());
  packed.set_quantum_m(bytes.Take<double>());
  const std::string rest = bytes.Rest();
  packed.set_data((flags & 8u) != 0 ? vantage::fuzz::Compress(rest) : rest);
  packed.set_crc32((flags & 16u) != 0 ? bytes.Take<std::uint32_t>() : vantage::Crc32(packed.data()));
  try {
    vantage::UnpackCloud(packed, 1u << 16);
  } catch (const vantage::CodecError&) {
  }
  return 0;
}
