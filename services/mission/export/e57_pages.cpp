#include "mission/export/e57_pages.hpp"

#include <stdexcept>

#include "mission/export/crc32c.hpp"

namespace vantage::mission {
namespace {

void WritePage(std::ofstream& stream, const std::vector<std::uint8_t>& payload) {
  const std::uint32_t crc = Crc32c(payload.data(), payload.size());
  const std::uint8_t big_endian[4] = {static_cast<std::uint8_t>(crc >> 24), static_cast<std::uint8_t>(crc >> 16),
                                      static_cast<std::uint8_t>(crc >> 8), static_cast<std::uint8_t>(crc)};
  stream.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  stream.write(reinterpret_cast<const char*>(big_endian), 4);
}

}  // namespace

void E57PageWriter::Append(const std::vector<std::uint8_t>& bytes) {
  std::size_t taken = 0;
  while (taken < bytes.size()) {
    const std::size_t room = kE57PagePayload - page_.size();
    const std::size_t count = std::min(room, bytes.size() - taken);
    page_.insert(page_.end(), bytes.begin() + static_cast<std::ptrdiff_t>(taken),
                 bytes.begin() + static_cast<std::ptrdiff_t>(taken + count));
    taken += count;
    logical_size_ += count;
    if (page_.size() == kE57PagePayload) FlushPage();
  }
}

void E57PageWriter::AlignTo4() {
  const std::uint64_t misalignment = logical_size_ % 4;
  if (misalignment != 0) Append(std::vector<std::uint8_t>(4 - misalignment, 0));
}

void E57PageWriter::FlushPage() {
  if (pages_written_ == 0) first_page_ = page_;
  WritePage(stream_, page_);
  ++pages_written_;
  page_.clear();
}

std::uint64_t E57PageWriter::Finish(const std::vector<std::uint8_t>& header) {
  if (!page_.empty()) {
    page_.resize(kE57PagePayload, 0);
    FlushPage();
  }
  if (header.size() > first_page_.size()) throw std::logic_error("E57 header larger than a page");
  std::copy(header.begin(), header.end(), first_page_.begin());
  stream_.seekp(0);
  WritePage(stream_, first_page_);
  stream_.seekp(0, std::ios::end);
  return pages_written_ * kE57PageSize;
}

}  // namespace vantage::mission
