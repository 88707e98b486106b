#pragma once

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <vector>

namespace vantage::mission {

// E57 stores its logical byte stream in 1024-byte physical pages, each ending in the CRC-32C of its first 1020 bytes
// (stored big-endian, as the reference implementation does and every reader expects). Offsets inside the file's
// header and XML are physical; lengths are logical.
inline constexpr std::uint64_t kE57PageSize = 1024;
inline constexpr std::uint64_t kE57PagePayload = kE57PageSize - 4;

inline std::uint64_t E57PhysicalOffset(std::uint64_t logical_offset) {
  return logical_offset / kE57PagePayload * kE57PageSize + logical_offset % kE57PagePayload;
}

// Appends logical bytes and writes each page as it fills; the first page is kept so the file header (which names
// offsets known only at the end) can be rewritten into it by Finish.
class E57PageWriter {
 public:
  explicit E57PageWriter(std::ofstream& stream) : stream_(stream) {}

  std::uint64_t logical_size() const { return logical_size_; }
  // The file's length once Finish has padded the last page.
  std::uint64_t physical_length() const {
    return (logical_size_ + kE57PagePayload - 1) / kE57PagePayload * kE57PageSize;
  }
  void Append(const std::vector<std::uint8_t>& bytes);
  // Zero bytes up to the next multiple of four (E57 sections and packets start 4-byte aligned).
  void AlignTo4();
  // Pads the last page, replaces the first `header.size()` logical bytes with `header` and rewrites page 0.
  // Returns the physical file length.
  std::uint64_t Finish(const std::vector<std::uint8_t>& header);

 private:
  void FlushPage();

  std::ofstream& stream_;
  std::vector<std::uint8_t> page_;
  std::vector<std::uint8_t> first_page_;
  std::uint64_t logical_size_ = 0;
  std::uint64_t pages_written_ = 0;
};

}  // namespace vantage::mission
