#pragma once

#include <optional>
#include <string>
#include <vector>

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

// Where PlaceTargetsInView puts targets: on a grid of directions across part of a camera's field of view.
struct TargetLayout {
  double pan_deg = 0.0;     // of the view's centre, from the world's x axis
  double tilt_deg = -15.0;  // down a little, so the lower rows land on the floor and the upper ones on walls
  double horizontal_fov_deg = 45.0;
  double vertical_fov_deg = 37.0;
  double fov_fraction = 0.7;  // the grid spans this share of the field of view each way
  int columns = 3;
  int rows = 3;
  double min_distance_m = 1.0;
  double min_incidence_cos = 0.3;  // no target on a surface seen at a grazing angle
  // A surface farther than this is not used: a 16 cm disc there gets too few scan samples to be found and measured.
  double max_distance_m = 100.0;
  // Where a direction's surface is out of range or grazing, the operator sets the target on a stand in free space,
  // facing the eye, at these depths in turn (a checkerboard over the grid, so neighbours differ in depth); empty puts
  // targets on surfaces only. The stand's thin mast is not modelled.
  std::vector<double> stand_depths_m;
  double stand_clearance_m = 0.3;  // a stand stays this far in front of the surface behind it
  // Above 0: a target is placed only where its disc, to 1.5 radii, is in clear sight from the eye and from four points
  // this far beside it across the view (the camera sits on the head beside the scanner): a disc partly hidden from
  // one sensor shows the scan and the camera different parts of it, so their centres disagree.
  double clear_sight_m = 0.0;
  CalibrationTarget target;  // size, temperature and reflectance of every target
};

// Empty when the layout is usable; else the first field out of range.
std::optional<std::string> Validate(const TargetLayout& layout);

// MoPATD's calibration set-up: targets spread through one camera view at different depths, as the 3 × 4 projective
// matrix needs points off a single plane. Each grid direction from `eye` places a target where it first hits a
// surface that is not glass, far and square enough; returns the targets placed (fewer than the grid where rays miss).
std::vector<CalibrationTarget> PlaceTargetsInView(World& world, const Eigen::Vector3d& eye,
                                                  const TargetLayout& layout = {});

// The simulated operator's set-up for a calibration mission: a 4 × 4 grid across the view of the camera at the
// calibration shot's pan and tilt (so every target is in that shot, none clipped by the image border), targets on
// surfaces within 3 m and on stands at 1.5, 2 and 2.5 m where the surface is farther or grazing, each in clear sight
// of both sensors. In a deep room (lab: the
// far wall 14 m away, the floor seen at 13° or less) surfaces alone give targets the 0.25° scan cannot resolve or one
// plane only, which the calibration rightly refuses.
TargetLayout CalibrationSetUp(double pan_deg, double tilt_deg, double horizontal_fov_deg, double vertical_fov_deg);

// Adds the target's disc to the world's mesh (class furniture, its own reflectance, its own base temperature) and to
// the world's list of targets. The disc faces `normal`.
void PlaceCalibrationTarget(World& world, const CalibrationTarget& target);

}  // namespace vantage::sim
