#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vantage::mission {

// One registered scan as the export writers take it: the points stay in the scanner's own frame and the pose says
// where that frame sits in the mission frame, so a writer can keep the scan structure (E57) or flatten it (LAS).
struct SurveyScan {
  std::string name;
  Eigen::Isometry3d pose_in_mission = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> points_in_scan;
  std::vector<float> intensities;     // empty, or one per point, >= 0
  std::vector<float> temperatures_k;  // empty, or one per point, > 0
};

// Throws std::invalid_argument naming the scan and the value when a scan is unusable: a name that is not UTF-8, has
// control characters or is over 1 KiB, a non-finite or non-rigid pose, a non-finite point, intensities or temperatures
// of the wrong count or out of range, or no scan at all.
void CheckSurveyScans(const std::vector<SurveyScan>& scans);

// True when every scan has intensities (temperatures): a file has one layout for all its points.
bool AllHaveIntensity(const std::vector<SurveyScan>& scans);
bool AllHaveTemperature(const std::vector<SurveyScan>& scans);

}  // namespace vantage::mission
