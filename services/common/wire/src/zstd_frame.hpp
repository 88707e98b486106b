#pragma once

// The zstd frames the wire formats carry (point chunks, thermal shots). `what` names the payload in error messages.

#include <cstddef>
#include <string>

namespace vantage {

std::string CompressFrame(const std::string& raw, int level, const std::string& what);

// The frame must hold exactly `expected_size` bytes, a size the caller derived from counts it validated; that is all
// that is allocated, whatever the frame's header claims, and a header claiming another size is refused first.
std::string DecompressFrame(const std::string& data, std::size_t expected_size, const std::string& what);

}  // namespace vantage
