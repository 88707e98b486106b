#pragma once

#include <cstddef>
#include <cstdint>

namespace vantage::mission {

// CRC-32C (Castagnoli: reflected polynomial 0x82F63B78, initial and final value 0xFFFFFFFF), the checksum E57
// puts at the end of every page. Crc32c("123456789") == 0xE3069283.
std::uint32_t Crc32c(const std::uint8_t* data, std::size_t size);

}  // namespace vantage::mission
