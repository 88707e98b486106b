#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace vantage::mission {

// LAS and E57 store every binary number little-endian (the E57 page checksum excepted): bytes are appended in that
// order whatever the host.
class LittleEndianBytes {
 public:
  template <typename Number>
  void Put(Number value) {
    static_assert(std::is_arithmetic_v<Number>);
    unsigned char raw[sizeof(Number)];
    std::memcpy(raw, &value, sizeof(Number));
    if constexpr (std::endian::native == std::endian::big) {
      for (std::size_t i = 0; i < sizeof(Number); ++i) bytes_.push_back(raw[sizeof(Number) - 1 - i]);
    } else {
      bytes_.insert(bytes_.end(), raw, raw + sizeof(Number));
    }
  }

  // `text` in a field of exactly `size` bytes, zero-padded (LAS's fixed char arrays); longer text is cut.
  void PutFixedText(const std::string& text, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) bytes_.push_back(i < text.size() ? static_cast<std::uint8_t>(text[i]) : 0);
  }

  void PutZeros(std::size_t count) { bytes_.insert(bytes_.end(), count, 0); }
  void PutBytes(const std::vector<std::uint8_t>& bytes) { bytes_.insert(bytes_.end(), bytes.begin(), bytes.end()); }

  std::size_t size() const { return bytes_.size(); }
  std::vector<std::uint8_t>& bytes() { return bytes_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

}  // namespace vantage::mission
