#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mission/export/mission_frame_crs.hpp"
#include "mission/export/survey_scan.hpp"

namespace vantage::mission {

struct LasSettings {
  double scale_m = 0.0005;            // coordinate quantum: 0.5 mm keeps every point within 0.25 mm
  float intensity_full_scale = 1.0F;  // the intensity written as 65535 (larger ones are clipped there)
  std::string coordinate_system_wkt = kMissionFrameWkt;
  std::string system_identifier = "Vantage mission";
  std::string generating_software = "Vantage export";
  std::uint16_t creation_day_of_year = 0;  // 1..366, 0 when unknown
  std::uint16_t creation_year = 0;
  std::array<std::uint8_t, 16> project_guid{};
};

// LAS 1.4, point data record format 6: every point in the mission frame, point_source_id = the scan's position in
// `scans` plus one (0 means "unknown source" in LAS), intensity * 65535 / intensity_full_scale, one return per pulse.
// A WKT coordinate-system record (LASF_Projection 2112) and, when every scan has temperatures, an extra-bytes record
// (LASF_Spec 4) describing a float `temperature` in kelvin appended to each point.
// Throws std::invalid_argument (bad scans or settings; nothing written) or std::runtime_error (I/O).
void WriteLas(const std::string& path, const std::vector<SurveyScan>& scans, const LasSettings& settings = {});

}  // namespace vantage::mission
