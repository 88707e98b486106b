#include "scan_temperatures.hpp"

#include <cmath>

namespace vantage::thermal_model {

ThermalScan ScanTemperatures(const PointCloud& scanner_points, const Eigen::Isometry3d& mission_from_scanner,
                             const std::vector<ThermalShot>& shots, const CameraCalibration& calibration,
                             const ThermalCloudSettings& settings) {
  ThermalScan scan;
  scan.mission_from_scanner = mission_from_scanner;
  if (shots.empty()) return scan;
  const PointTemperatures temperatures = TemperaturesOfScan(scanner_points.points, shots, calibration, settings);
  scan.scanner_points.reserve(temperatures.with_temperature);
  scan.temperature_c.reserve(temperatures.with_temperature);
  scan.weight.reserve(temperatures.with_temperature);
  for (std::size_t i = 0; i < scanner_points.size(); ++i) {
    if (!std::isfinite(temperatures.celsius[i])) continue;
    scan.scanner_points.push_back(scanner_points.points[i].cast<float>());
    scan.temperature_c.push_back(temperatures.celsius[i]);
    scan.weight.push_back(temperatures.weight[i]);
  }
  return scan;
}

}  // namespace vantage::thermal_model
