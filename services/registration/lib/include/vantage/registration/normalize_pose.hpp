#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud.hpp"

namespace vantage::registration {

// BIMBot 3.2.3 pose normalization of a mission's first scan.
struct NormalizePoseSettings {
  // The floor from the data: the horizontal plane below the scanner that RANSAC finds the most support for, on the
  // scan thinned to voxels (so support measures area, not the density near the scanner). Horizontal: its normal
  // within max_floor_tilt_deg of the scanner's Z (a scanner stands roughly upright); below: the scanner at least
  // min_scanner_height_m above it (a ceiling, or a table top the scanner looks down on only from close by, loses to
  // the floor's larger area). Candidates within floor_search_radius_m horizontally: a road or a hall far away is
  // rarely one plane with the ground under the robot.
  double floor_voxel_m = 0.1;
  double floor_ransac_inlier_m = 0.05;
  int floor_ransac_iterations = 400;
  double max_floor_tilt_deg = 15.0;
  double min_scanner_height_m = 0.1;
  std::size_t min_floor_voxels = 50;
  // Floor candidates when a mast height is given (the override): within this band of z = -height, and within
  // floor_search_radius_m (a tilt of a few degrees moves far floor points out of any narrow band; the refit below then
  // collects them all).
  double floor_band_m = 0.25;
  double floor_search_radius_m = 10.0;
  double floor_inlier_m = 0.03;
  int floor_refits = 3;
  // RANSAC for vertical planes.
  double wall_voxel_m = 0.05;
  int ransac_iterations = 800;
  double wall_inlier_m = 0.02;
  double max_wall_normal_z = 0.1;    // |normal·Z|: vertical within ≈ 6°
  double min_wall_z_extent_m = 0.7;  // the paper's threshold
  std::size_t min_wall_inliers = 200;
  std::uint64_t seed = 1;
};

struct NormalizedPose {
  // Maps scanner-frame points into the mission frame: floor normal on +Z, floor at z = 0 (the scanner then sits at
  // z ≈ its height), dominant wall normal on the X axis, scanner at x = y = 0.
  Eigen::Isometry3d scanner_pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d floor_normal = Eigen::Vector3d::UnitZ();  // in the scanner frame
  Eigen::Vector3d wall_normal = Eigen::Vector3d::UnitX();   // in the levelled frame
  std::size_t floor_points = 0;
  std::size_t wall_points = 0;
  bool ok = false;
  std::string reason;  // why the scan cannot be normalized (no points), when !ok
  // What was not found, while ok: with no floor the scan is left unlevelled, with no wall its heading stays; the
  // mission goes on in that frame.
  std::string warning;
};

// Least-squares (total) plane fit: unit normal and a point on the plane.
bool FitPlane(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& normal, Eigen::Vector3d& centroid);

// `scanner_height_m` > 0: the mast height as given (an override), the floor is searched in a band around it; 0: the
// floor is found from the data, wherever it is below the scanner.
NormalizedPose NormalizePose(const PointCloud& scan, double scanner_height_m,
                             const NormalizePoseSettings& settings = {});

}  // namespace vantage::registration
