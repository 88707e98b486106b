#include "mission/export/survey_scan.hpp"

#include <cmath>
#include <stdexcept>

namespace vantage::mission {
namespace {

[[noreturn]] void Fail(std::size_t index, const std::string& name, const std::string& what) {
  throw std::invalid_argument("export: scan " + std::to_string(index) + " ('" + name + "'): " + what);
}

[[noreturn]] void Fail(std::size_t index, const SurveyScan& scan, const std::string& what) {
  Fail(index, scan.name, what);
}

// E57's XML must be UTF-8: a name that is not would make the whole file unreadable.
bool IsUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80           ? 1
                               : (lead >> 5) == 0x6  ? 2
                               : (lead >> 4) == 0xE  ? 3
                               : (lead >> 3) == 0x1E ? 4
                                                     : 0;
    if (length == 0 || i + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return false;
    }
    i += length;
  }
  return true;
}

void CheckPose(std::size_t index, const SurveyScan& scan) {
  const Eigen::Matrix4d& matrix = scan.pose_in_mission.matrix();
  if (!matrix.allFinite()) Fail(index, scan, "pose is not finite");
  const Eigen::Matrix3d rotation = scan.pose_in_mission.linear();
  // A writer stores the rotation as a unit quaternion: anything but a rotation would be silently changed.
  const double orthogonality_error = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality_error > 1e-6 || rotation.determinant() < 0.0) Fail(index, scan, "pose is not a rigid motion");
}

}  // namespace

void CheckSurveyScans(const std::vector<SurveyScan>& scans) {
  if (scans.empty()) throw std::invalid_argument("export: no scans");
  for (std::size_t index = 0; index < scans.size(); ++index) {
    const SurveyScan& scan = scans[index];
    // Names go into E57's XML, where control characters are not allowed at all.
    if (scan.name.size() > 1024) Fail(index, scan.name.substr(0, 64), "name longer than 1024 bytes");
    for (char c : scan.name) {
      if (static_cast<unsigned char>(c) < 0x20) Fail(index, "", "name has a control character");
    }
    if (!IsUtf8(scan.name)) Fail(index, "", "name is not UTF-8");
    CheckPose(index, scan);
    for (const Eigen::Vector3d& point : scan.points_in_scan) {
      if (!point.allFinite()) Fail(index, scan, "a point is not finite");
    }
    if (!scan.intensities.empty() && scan.intensities.size() != scan.points_in_scan.size()) {
      Fail(index, scan,
           "intensities: " + std::to_string(scan.intensities.size()) + " for " +
               std::to_string(scan.points_in_scan.size()) + " points");
    }
    for (float intensity : scan.intensities) {
      if (!std::isfinite(intensity) || intensity < 0.0F) Fail(index, scan, "an intensity is negative or not finite");
    }
    if (!scan.temperatures_k.empty() && scan.temperatures_k.size() != scan.points_in_scan.size()) {
      Fail(index, scan,
           "temperatures: " + std::to_string(scan.temperatures_k.size()) + " for " +
               std::to_string(scan.points_in_scan.size()) + " points");
    }
    for (float temperature_k : scan.temperatures_k) {
      if (!std::isfinite(temperature_k) || temperature_k <= 0.0F) {
        Fail(index, scan, "a temperature is not a positive finite kelvin value");
      }
    }
  }
}

bool AllHaveIntensity(const std::vector<SurveyScan>& scans) {
  for (const SurveyScan& scan : scans) {
    if (scan.intensities.empty() && !scan.points_in_scan.empty()) return false;
  }
  return true;
}

bool AllHaveTemperature(const std::vector<SurveyScan>& scans) {
  for (const SurveyScan& scan : scans) {
    if (scan.temperatures_k.empty() && !scan.points_in_scan.empty()) return false;
  }
  return true;
}

}  // namespace vantage::mission
