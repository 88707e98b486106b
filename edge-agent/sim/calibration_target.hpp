#pragma once

#include <Eigen/Core>

namespace vantage::sim {

struct World;

// A thermal-camera calibration target like MoPATD's: a cold body (an ice cube) carrying a retro-reflective disc, so it
// stands out both in the scanner's reflectance (saturated intensity) and in the thermal image (cold spot).
struct CalibrationTarget {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();   // on the surface it is stuck to, world frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // towards the scanner's side of that surface
  double radius_m = 0.08;
  double standoff_m = 0.01;  // the disc sits this far in front of the surface
  double temperature_k = 273.15;
  // Retro-reflective sheeting returns several times what a white Lambertian surface does, so the scanner saturates.
  double reflectance = 3.0;
  int segments = 24;  // of the disc's polygon
};

// Adds the target's disc to the world's mesh (class furniture, its own reflectance, its own base temperature) and to
// the world's list of targets. The disc faces `normal`.
void PlaceCalibrationTarget(World& world, const CalibrationTarget& target);

}  // namespace vantage::sim
