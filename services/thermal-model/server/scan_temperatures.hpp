#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "mission_thermal.hpp"
#include "vantage/geometry/point_cloud.hpp"
#include "vantage/thermal_model/thermal_cloud.hpp"
#include "vantage/thermal_model/thermal_shot.hpp"

namespace vantage::thermal_model {

// MoPATD 58.3.2 for one added scan: its points' temperatures through the robot's calibration (TemperaturesOfScan),
// kept as the points that got one, in the scanner frame, with the scan's pose. A shot whose size differs from the
// calibration's is the caller's error (std::invalid_argument).
ThermalScan ScanTemperatures(const PointCloud& scanner_points, const Eigen::Isometry3d& mission_from_scanner,
                             const std::vector<ThermalShot>& shots, const CameraCalibration& calibration,
                             const ThermalCloudSettings& settings);

}  // namespace vantage::thermal_model
