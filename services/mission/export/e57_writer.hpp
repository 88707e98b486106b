#pragma once

#include <string>
#include <vector>

#include "mission/export/e57_settings.hpp"
#include "mission/export/survey_scan.hpp"

namespace vantage::mission {

// ASTM E2807 (E57 1.0): one data3D entry per scan with its pose in the mission frame (unit quaternion + translation)
// and its points in the scan's own frame as double cartesianX/Y/Z, single-precision intensity (with intensityLimits)
// when every scan has intensities, and the extension field `vantage:temperature` (kelvin, single) when every scan has
// temperatures. Each scan's points are one compressed vector binary section: data packets (at most 64 KiB) then the
// index packets that point at them. Every 1024-byte page ends in its CRC-32C.
// Throws std::invalid_argument (bad scans; nothing written) or std::runtime_error (I/O).
void WriteE57(const std::string& path, const std::vector<SurveyScan>& scans, const E57Settings& settings = {});

}  // namespace vantage::mission
