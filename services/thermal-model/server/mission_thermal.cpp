#include "mission_thermal.hpp"

#include <set>

namespace vantage::thermal_model {

void MissionThermal::Put(const std::string& scan_id, ThermalScan scan) {
  ++version_;
  if (scan.scanner_points.empty()) {
    scans_.erase(scan_id);
    return;
  }
  scans_[scan_id] = std::move(scan);
}

void MissionThermal::Forget(const std::string& scan_id) {
  if (scans_.erase(scan_id) > 0) ++version_;
}

void MissionThermal::UpdatePoses(const std::vector<std::pair<std::string, Eigen::Isometry3d>>& poses) {
  std::set<std::string> named;
  for (const auto& [scan_id, pose] : poses) {
    named.insert(scan_id);
    const auto found = scans_.find(scan_id);
    if (found == scans_.end()) continue;
    if (found->second.mission_from_scanner.matrix() == pose.matrix()) continue;
    found->second.mission_from_scanner = pose;
    ++version_;
  }
  for (auto it = scans_.begin(); it != scans_.end();) {
    if (named.count(it->first) == 0) {
      it = scans_.erase(it);
      ++version_;
    } else {
      ++it;
    }
  }
}

std::vector<ThermalPoints> MissionThermal::MissionPoints() const {
  std::vector<ThermalPoints> out;
  out.reserve(scans_.size());
  for (const auto& [scan_id, scan] : scans_) {
    ThermalPoints& points = out.emplace_back();
    points.points_mission.reserve(scan.scanner_points.size());
    for (const Eigen::Vector3f& point : scan.scanner_points) {
      points.points_mission.push_back(scan.mission_from_scanner * point.cast<double>());
    }
    points.temperature_c = scan.temperature_c;
    points.weight = scan.weight;
  }
  return out;
}

std::vector<std::string> MissionThermal::ScanIds() const {
  std::vector<std::string> ids;
  for (const auto& entry : scans_) ids.push_back(entry.first);
  return ids;
}

std::size_t MissionThermal::PointCount() const {
  std::size_t count = 0;
  for (const auto& entry : scans_) count += entry.second.scanner_points.size();
  return count;
}

}  // namespace vantage::thermal_model
