#pragma once

#include <cstdint>
#include <vector>

#include "mission/export/survey_scan.hpp"

namespace vantage::mission {

// One scan's compressed vector binary section, laid out for the logical offset it will start at (a multiple of
// four): the 32-byte section header, data packets (at most max_data_packet_bytes) holding a bytestream per prototype
// field (x, y, z doubles; then intensity and temperature singles when present), then the index packets, top level last.
std::vector<std::uint8_t> E57CompressedVectorSection(const SurveyScan& scan, bool with_intensity, bool with_temperature,
                                                     std::uint64_t logical_offset, std::size_t max_data_packet_bytes);

}  // namespace vantage::mission
