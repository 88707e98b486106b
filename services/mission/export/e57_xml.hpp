#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mission/export/e57_settings.hpp"
#include "mission/export/survey_scan.hpp"

namespace vantage::mission {

// Where one scan's compressed vector section landed, for the XML that describes it.
struct E57ScanSection {
  std::uint64_t physical_offset = 0;
  std::uint64_t record_count = 0;
  bool with_intensity = false;
  bool with_temperature = false;
  float intensity_min = 0.0F;
  float intensity_max = 1.0F;
};

// The XML section: e57Root with one data3D child per scan (guid, name, pose as unit quaternion + translation, the
// cartesian bounds in the scan's own frame, intensity limits, the points' prototype) and an empty images2D.
std::string E57Xml(const std::vector<SurveyScan>& scans, const std::vector<E57ScanSection>& sections,
                   const E57Settings& settings);

}  // namespace vantage::mission
