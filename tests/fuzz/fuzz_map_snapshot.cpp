// OccupancyMap::Deserialize on the input, or (flag) on the input compressed by the harness, so the fuzzer reaches
// the snapshot's own layout (magic, settings, octrees, scans, cells) behind the zstd frame.
#include <stdexcept>

#include "fuzz_bytes.hpp"
#include "vantage/nbv/occupancy_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vantage::fuzz::Bytes bytes(data, size);
  const auto flags = bytes.Take<std::uint8_t>();
  const std::string rest = bytes.Rest();
  try {
    vantage::nbv::OccupancyMap::Deserialize((flags & 1u) != 0 ? vantage::fuzz::Compress(rest) : rest, 16u << 20);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
