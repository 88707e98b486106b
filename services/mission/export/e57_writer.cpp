#include "mission/export/e57_writer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mission/export/e57_compressed_vector.hpp"
#include "mission/export/e57_pages.hpp"
#include "mission/export/e57_xml.hpp"
#include "mission/export/little_endian.hpp"
#include "mission/export/partial_file.hpp"

namespace vantage::mission {
namespace {

constexpr std::size_t kFileHeaderSize = 48;

std::vector<std::uint8_t> FileHeader(std::uint64_t physical_length, std::uint64_t xml_physical_offset,
                                     std::uint64_t xml_logical_length) {
  LittleEndianBytes out;
  out.PutFixedText("ASTM-E57", 8);
  out.Put<std::uint32_t>(1);  // version 1.0
  out.Put<std::uint32_t>(0);
  out.Put<std::uint64_t>(physical_length);
  out.Put<std::uint64_t>(xml_physical_offset);
  out.Put<std::uint64_t>(xml_logical_length);
  out.Put<std::uint64_t>(kE57PageSize);
  return std::move(out.bytes());
}

void CheckSettings(const E57Settings& settings) {
  if (settings.file_guid.empty()) throw std::invalid_argument("export: E57 file_guid is empty");
  if (!std::isfinite(settings.creation_gps_time_s) || settings.creation_gps_time_s < 0.0) {
    throw std::invalid_argument("export: E57 creation_gps_time_s must be finite and >= 0");
  }
  if (settings.max_data_packet_bytes < 64 || settings.max_data_packet_bytes > 65536) {
    throw std::invalid_argument("export: E57 max_data_packet_bytes must be in [64, 65536]");
  }
}

}  // namespace

void WriteE57(const std::string& path, const std::vector<SurveyScan>& scans, const E57Settings& settings) {
  CheckSurveyScans(scans);
  CheckSettings(settings);
  const bool with_intensity = AllHaveIntensity(scans);
  const bool with_temperature = AllHaveTemperature(scans);

  PartialFile file(path);
  E57PageWriter pages(file.stream());
  pages.Append(std::vector<std::uint8_t>(kFileHeaderSize, 0));  // rewritten by Finish

  std::vector<E57ScanSection> sections;
  for (const SurveyScan& scan : scans) {
    pages.AlignTo4();
    E57ScanSection section;
    section.physical_offset = E57PhysicalOffset(pages.logical_size());
    section.record_count = scan.points_in_scan.size();
    section.with_intensity = with_intensity;
    section.with_temperature = with_temperature;
    if (with_intensity && !scan.intensities.empty()) {
      const auto [min, max] = std::minmax_element(scan.intensities.begin(), scan.intensities.end());
      section.intensity_min = *min;
      section.intensity_max = *max > *min ? *max : *min + 1.0F;  // limits span a range even when all are equal
    }
    pages.Append(E57CompressedVectorSection(scan, with_intensity, with_temperature, pages.logical_size(),
                                            static_cast<std::size_t>(settings.max_data_packet_bytes)));
    sections.push_back(section);
  }

  pages.AlignTo4();
  const std::uint64_t xml_physical_offset = E57PhysicalOffset(pages.logical_size());
  const std::string xml = E57Xml(scans, sections, settings);
  pages.Append(std::vector<std::uint8_t>(xml.begin(), xml.end()));
  const std::uint64_t physical_length = pages.physical_length();
  pages.Finish(FileHeader(physical_length, xml_physical_offset, xml.size()));
  file.Commit();
}

}  // namespace vantage::mission
