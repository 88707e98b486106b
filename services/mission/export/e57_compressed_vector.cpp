#include "mission/export/e57_compressed_vector.hpp"

#include <algorithm>
#include <stdexcept>

#include "mission/export/e57_pages.hpp"
#include "mission/export/little_endian.hpp"

namespace vantage::mission {
namespace {

constexpr std::size_t kSectionHeaderSize = 32;
constexpr std::size_t kIndexHeaderSize = 16;
constexpr std::size_t kIndexEntrySize = 16;
constexpr std::size_t kMaxIndexEntries = 2048;

struct IndexEntry {
  std::uint64_t first_record = 0;
  std::uint64_t physical_offset = 0;
};

void PadTo4(LittleEndianBytes& out) {
  while (out.size() % 4 != 0) out.Put<std::uint8_t>(0);
}

void PatchLength(LittleEndianBytes& out, std::size_t packet_start) {
  const std::size_t length_minus_one = out.size() - packet_start - 1;
  out.bytes()[packet_start + 2] = static_cast<std::uint8_t>(length_minus_one & 0xFFU);
  out.bytes()[packet_start + 3] = static_cast<std::uint8_t>(length_minus_one >> 8);
}

void PutDataPacket(LittleEndianBytes& out, const SurveyScan& scan, std::size_t first, std::size_t count,
                   bool with_intensity, bool with_temperature) {
  const std::size_t stream_count = 3 + (with_intensity ? 1 : 0) + (with_temperature ? 1 : 0);
  const std::size_t packet_start = out.size();
  out.Put<std::uint8_t>(1);   // data packet
  out.Put<std::uint8_t>(0);   // flags
  out.Put<std::uint16_t>(0);  // length, patched below
  out.Put<std::uint16_t>(static_cast<std::uint16_t>(stream_count));
  for (int axis = 0; axis < 3; ++axis) out.Put<std::uint16_t>(static_cast<std::uint16_t>(count * 8));
  if (with_intensity) out.Put<std::uint16_t>(static_cast<std::uint16_t>(count * 4));
  if (with_temperature) out.Put<std::uint16_t>(static_cast<std::uint16_t>(count * 4));
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t i = first; i < first + count; ++i) out.Put<double>(scan.points_in_scan[i][axis]);
  }
  if (with_intensity) {
    for (std::size_t i = first; i < first + count; ++i) out.Put<float>(scan.intensities[i]);
  }
  if (with_temperature) {
    for (std::size_t i = first; i < first + count; ++i) out.Put<float>(scan.temperatures_k[i]);
  }
  PadTo4(out);
  PatchLength(out, packet_start);
}

// One level of the index: packets of up to 2048 entries. Returns the entries the level above points with.
std::vector<IndexEntry> PutIndexLevel(LittleEndianBytes& out, const std::vector<IndexEntry>& entries,
                                      std::uint8_t level, std::uint64_t logical_offset) {
  std::vector<IndexEntry> above;
  for (std::size_t first = 0; first < entries.size(); first += kMaxIndexEntries) {
    const std::size_t count = std::min(kMaxIndexEntries, entries.size() - first);
    const std::size_t packet_start = out.size();
    above.push_back({entries[first].first_record, E57PhysicalOffset(logical_offset + packet_start)});
    out.Put<std::uint8_t>(0);  // index packet
    out.Put<std::uint8_t>(0);
    out.Put<std::uint16_t>(0);  // length, patched below
    out.Put<std::uint16_t>(static_cast<std::uint16_t>(count));
    out.Put<std::uint8_t>(level);
    out.PutZeros(9);
    for (std::size_t i = first; i < first + count; ++i) {
      out.Put<std::uint64_t>(entries[i].first_record);
      out.Put<std::uint64_t>(entries[i].physical_offset);
    }
    PatchLength(out, packet_start);
  }
  return above;
}

}  // namespace

std::vector<std::uint8_t> E57CompressedVectorSection(const SurveyScan& scan, bool with_intensity, bool with_temperature,
                                                     std::uint64_t logical_offset, std::size_t max_data_packet_bytes) {
  if (logical_offset % 4 != 0) throw std::logic_error("E57 section not 4-byte aligned");
  const std::size_t stream_count = 3 + (with_intensity ? 1 : 0) + (with_temperature ? 1 : 0);
  const std::size_t bytes_per_record = 24 + (with_intensity ? 4 : 0) + (with_temperature ? 4 : 0);
  const std::size_t packet_header_size = 6 + 2 * stream_count;
  // The packets' length field is 16-bit (length minus one): 65536 bytes at most, padding included.
  if (max_data_packet_bytes > 65536 || max_data_packet_bytes < packet_header_size + 3 + bytes_per_record) {
    throw std::logic_error("E57 data packet size out of range");
  }
  const std::size_t records_per_packet = (max_data_packet_bytes - packet_header_size - 3) / bytes_per_record;

  LittleEndianBytes out;
  out.PutZeros(kSectionHeaderSize);  // written once the offsets are known
  std::vector<IndexEntry> data_packets;
  const std::size_t record_count = scan.points_in_scan.size();
  for (std::size_t first = 0; first < record_count; first += records_per_packet) {
    data_packets.push_back({first, E57PhysicalOffset(logical_offset + out.size())});
    PutDataPacket(out, scan, first, std::min(records_per_packet, record_count - first), with_intensity,
                  with_temperature);
  }
  // Readers find the data from dataPhysicalOffset; the index (top level last) lets them seek by record number.
  std::uint64_t index_offset = 0;
  std::vector<IndexEntry> level_entries = data_packets;
  for (std::uint8_t level = 0; !level_entries.empty(); ++level) {
    level_entries = PutIndexLevel(out, level_entries, level, logical_offset);
    if (level_entries.size() == 1) {
      index_offset = level_entries.front().physical_offset;
      break;
    }
  }

  LittleEndianBytes header;
  header.Put<std::uint8_t>(1);  // compressed vector section
  header.PutZeros(7);
  header.Put<std::uint64_t>(out.size());
  // An empty scan has no packets: its data offset is where they would start.
  header.Put<std::uint64_t>(E57PhysicalOffset(logical_offset + kSectionHeaderSize));
  header.Put<std::uint64_t>(index_offset);
  std::copy(header.bytes().begin(), header.bytes().end(), out.bytes().begin());
  return std::move(out.bytes());
}

}  // namespace vantage::mission
