#include "eval/errors.hpp"

#include <algorithm>

#include "vantage/geometry/pose.hpp"

namespace vantage::eval {

RegistrationErrors ComputeRegistrationErrors(std::vector<ScanPoses> scans) {
  RegistrationErrors errors;
  if (scans.empty()) return errors;
  std::sort(scans.begin(), scans.end(), [](const ScanPoses& a, const ScanPoses& b) { return a.sequence < b.sequence; });
  errors.world_from_mission = scans.front().true_world * scans.front().estimated_mission.inverse();
  for (const ScanPoses& scan : scans) {
    const Eigen::Isometry3d estimated_world = errors.world_from_mission * scan.estimated_mission;
    const ScanError error{scan.sequence, TranslationDistance(estimated_world, scan.true_world),
                          RotationAngleDeg(estimated_world, scan.true_world)};
    errors.max_translation_m = std::max(errors.max_translation_m, error.translation_m);
    errors.max_rotation_deg = std::max(errors.max_rotation_deg, error.rotation_deg);
    errors.per_scan.push_back(error);
  }
  return errors;
}

}  // namespace vantage::eval
