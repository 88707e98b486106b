#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/thermal_model/thermal_voxel_model.hpp"

namespace vantage::thermal_model {

// One scan's temperatures: the scanner-frame points that got one (through the robot's calibration, occlusion-checked
// and vignetting-corrected) and the pose that puts them in the mission frame.
struct ThermalScan {
  Eigen::Isometry3d mission_from_scanner = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3f> scanner_points;
  std::vector<float> temperature_c;
  std::vector<float> weight;  // the fusion weight of the shots that saw the point (TemperaturesOfScan)
};

// The thermal points of a mission's scans kept beside its PlaneMap, in the scanner frame so that a pose the pose
// graph moves moves them (SyncPoses) without recomputing a temperature. `Version` changes with every change, so the
// thermal results built from a version can be reused until the next.
class MissionThermal {
 public:
  // Adds or replaces a scan (a repeat after a lost answer is harmless); a scan without temperatures is forgotten.
  void Put(const std::string& scan_id, ThermalScan scan);
  void Forget(const std::string& scan_id);
  // Moves the scans named; scans not held are ignored (the plane map names them missing). Drops the scans held that
  // are not named at all: the mission no longer has them registered.
  void UpdatePoses(const std::vector<std::pair<std::string, Eigen::Isometry3d>>& poses);

  // Each scan's points in the mission frame at its current pose, in scan-id order (ScanIds()).
  std::vector<ThermalPoints> MissionPoints() const;
  std::vector<std::string> ScanIds() const;
  std::size_t PointCount() const;
  std::uint64_t Version() const { return version_; }

 private:
  std::map<std::string, ThermalScan> scans_;
  std::uint64_t version_ = 0;
};

}  // namespace vantage::thermal_model
