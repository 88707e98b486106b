#include "mission/export/las_writer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mission/export/little_endian.hpp"
#include "mission/export/partial_file.hpp"

namespace vantage::mission {
namespace {

constexpr std::uint16_t kHeaderSize = 375;
constexpr std::uint16_t kVlrHeaderSize = 54;
constexpr std::uint16_t kFormat6Size = 30;
constexpr std::uint16_t kExtraBytesDescriptorSize = 192;
constexpr std::uint8_t kExtraBytesFloat = 9;

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
};

Bounds MissionBounds(const std::vector<SurveyScan>& scans) {
  Bounds bounds;
  for (const SurveyScan& scan : scans) {
    for (const Eigen::Vector3d& point : scan.points_in_scan) {
      const Eigen::Vector3d in_mission = scan.pose_in_mission * point;
      bounds.min = bounds.min.cwiseMin(in_mission);
      bounds.max = bounds.max.cwiseMax(in_mission);
    }
  }
  if (!std::isfinite(bounds.min.x())) bounds.min = bounds.max = Eigen::Vector3d::Zero();
  return bounds;
}

void CheckSettings(const LasSettings& settings, std::size_t scan_count) {
  if (!std::isfinite(settings.scale_m) || settings.scale_m < 1e-6 || settings.scale_m > 0.001) {
    throw std::invalid_argument("export: LAS scale_m must be in [1e-6, 0.001] (1 mm or finer)");
  }
  if (!std::isfinite(settings.intensity_full_scale) || settings.intensity_full_scale <= 0.0F) {
    throw std::invalid_argument("export: LAS intensity_full_scale must be positive and finite");
  }
  if (settings.creation_day_of_year > 366) throw std::invalid_argument("export: LAS creation_day_of_year > 366");
  if (scan_count > std::numeric_limits<std::uint16_t>::max() - 1) {
    throw std::invalid_argument("export: LAS point_source_id holds at most 65534 scans");
  }
  if (settings.coordinate_system_wkt.empty() || settings.coordinate_system_wkt.size() >= 65535) {
    throw std::invalid_argument("export: LAS coordinate_system_wkt must be 1..65534 characters");
  }
}

// The offset is the bounds' centre on the scale grid, so the int32 coordinates reach ±2^31 quanta either side.
Eigen::Vector3d ChooseOffset(const Bounds& bounds, double scale_m) {
  Eigen::Vector3d offset;
  for (int axis = 0; axis < 3; ++axis) {
    offset[axis] = std::round((bounds.min[axis] + bounds.max[axis]) / 2.0 / scale_m) * scale_m;
    const double reach = std::max(bounds.max[axis] - offset[axis], offset[axis] - bounds.min[axis]) / scale_m;
    if (reach > 2147483000.0) throw std::invalid_argument("export: LAS extent too large for scale_m");
  }
  return offset;
}

void PutVlrHeader(LittleEndianBytes& out, const std::string& user_id, std::uint16_t record_id, std::size_t payload_size,
                  const std::string& description) {
  out.Put<std::uint16_t>(0);
  out.PutFixedText(user_id, 16);
  out.Put<std::uint16_t>(record_id);
  out.Put<std::uint16_t>(static_cast<std::uint16_t>(payload_size));
  out.PutFixedText(description, 32);
}

void PutTemperatureDescriptor(LittleEndianBytes& out) {
  out.PutZeros(2);
  out.Put<std::uint8_t>(kExtraBytesFloat);
  out.Put<std::uint8_t>(0);  // options: no no_data, min, max, scale or offset
  out.PutFixedText("temperature", 32);
  out.PutZeros(4);
  out.PutZeros(24 * 3);  // no_data, min, max
  out.PutZeros(24 * 2);  // scale, offset (unused: options say so)
  out.PutFixedText("surface temperature, kelvin", 32);
}

LittleEndianBytes Header(const LasSettings& settings, const Bounds& bounds, const Eigen::Vector3d& offset,
                         std::uint32_t vlr_count, std::uint32_t point_data_offset, std::uint16_t record_size,
                         std::uint64_t point_count) {
  LittleEndianBytes out;
  out.PutFixedText("LASF", 4);
  out.Put<std::uint16_t>(0);  // file source id
  // Bit 0: GPS time is adjusted standard time; bit 4: the coordinate system is WKT (required for formats 6-10).
  out.Put<std::uint16_t>(0x0011);
  for (std::uint8_t byte : settings.project_guid) out.Put<std::uint8_t>(byte);
  out.Put<std::uint8_t>(1);
  out.Put<std::uint8_t>(4);
  out.PutFixedText(settings.system_identifier, 32);
  out.PutFixedText(settings.generating_software, 32);
  out.Put<std::uint16_t>(settings.creation_day_of_year);
  out.Put<std::uint16_t>(settings.creation_year);
  out.Put<std::uint16_t>(kHeaderSize);
  out.Put<std::uint32_t>(point_data_offset);
  out.Put<std::uint32_t>(vlr_count);
  out.Put<std::uint8_t>(6);
  out.Put<std::uint16_t>(record_size);
  // LAS 1.4 requires the legacy counts to be zero for point formats 6-10 (no legacy reader can read them).
  out.Put<std::uint32_t>(0);
  out.PutZeros(5 * 4);
  for (int axis = 0; axis < 3; ++axis) out.Put<double>(settings.scale_m);
  for (int axis = 0; axis < 3; ++axis) out.Put<double>(offset[axis]);
  for (int axis = 0; axis < 3; ++axis) {
    out.Put<double>(bounds.max[axis]);
    out.Put<double>(bounds.min[axis]);
  }
  out.Put<std::uint64_t>(0);  // no waveform data
  out.Put<std::uint64_t>(0);  // no extended VLRs
  out.Put<std::uint32_t>(0);
  out.Put<std::uint64_t>(point_count);
  out.Put<std::uint64_t>(point_count);  // every point is the first (and only) return of its pulse
  out.PutZeros(14 * 8);
  return out;
}

std::int32_t Quantize(double value, double offset, double scale_m) {
  return static_cast<std::int32_t>(std::llround((value - offset) / scale_m));
}

}  // namespace

void WriteLas(const std::string& path, const std::vector<SurveyScan>& scans, const LasSettings& settings) {
  CheckSurveyScans(scans);
  CheckSettings(settings, scans.size());
  const bool with_intensity = AllHaveIntensity(scans);
  const bool with_temperature = AllHaveTemperature(scans);

  // The mission-frame bounds are in the header and choose the offset, before any point is written.
  const Bounds bounds = MissionBounds(scans);
  const Eigen::Vector3d offset = ChooseOffset(bounds, settings.scale_m);
  std::uint64_t point_count = 0;
  for (const SurveyScan& scan : scans) point_count += scan.points_in_scan.size();

  LittleEndianBytes records;
  const std::string wkt = settings.coordinate_system_wkt;
  PutVlrHeader(records, "LASF_Projection", 2112, wkt.size() + 1, "Vantage mission frame (WKT1)");
  records.PutFixedText(wkt, wkt.size() + 1);
  std::uint32_t vlr_count = 1;
  if (with_temperature) {
    PutVlrHeader(records, "LASF_Spec", 4, kExtraBytesDescriptorSize, "Extra bytes: temperature");
    PutTemperatureDescriptor(records);
    ++vlr_count;
  }
  const std::uint16_t record_size = with_temperature ? kFormat6Size + 4 : kFormat6Size;
  const auto point_data_offset = static_cast<std::uint32_t>(kHeaderSize + records.size());

  PartialFile file(path);
  std::ofstream& stream = file.stream();
  const LittleEndianBytes header =
      Header(settings, bounds, offset, vlr_count, point_data_offset, record_size, point_count);
  stream.write(reinterpret_cast<const char*>(header.bytes().data()), static_cast<std::streamsize>(header.size()));
  stream.write(reinterpret_cast<const char*>(records.bytes().data()), static_cast<std::streamsize>(records.size()));

  for (std::size_t scan_index = 0; scan_index < scans.size(); ++scan_index) {
    const SurveyScan& scan = scans[scan_index];
    LittleEndianBytes points;
    points.bytes().reserve(scan.points_in_scan.size() * record_size);
    for (std::size_t i = 0; i < scan.points_in_scan.size(); ++i) {
      const Eigen::Vector3d in_mission = scan.pose_in_mission * scan.points_in_scan[i];
      for (int axis = 0; axis < 3; ++axis)
        points.Put<std::int32_t>(Quantize(in_mission[axis], offset[axis], settings.scale_m));
      const double scaled =
          with_intensity ? std::min(1.0, double{scan.intensities[i]} / settings.intensity_full_scale) * 65535.0 : 0.0;
      points.Put<std::uint16_t>(static_cast<std::uint16_t>(std::lround(scaled)));
      points.Put<std::uint8_t>(0x11);  // return 1 of 1
      points.Put<std::uint8_t>(0);     // classification flags, channel, scan direction, edge
      points.Put<std::uint8_t>(0);     // classification: created, never classified
      points.Put<std::uint8_t>(0);     // user data
      points.Put<std::int16_t>(0);     // scan angle
      points.Put<std::uint16_t>(static_cast<std::uint16_t>(scan_index + 1));
      points.Put<double>(0.0);  // GPS time: scans carry none per point
      if (with_temperature) points.Put<float>(scan.temperatures_k[i]);
    }
    stream.write(reinterpret_cast<const char*>(points.bytes().data()), static_cast<std::streamsize>(points.size()));
  }
  file.Commit();
}

}  // namespace vantage::mission
