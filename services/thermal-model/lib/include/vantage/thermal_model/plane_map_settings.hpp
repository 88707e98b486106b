#pragma once

#include <optional>
#include <string>

namespace vantage::thermal_model {

// The parametric expression map's parameters (wall-climbing paper III.B, one field per step), with units in the
// names. One set of defaults: the service, the demo and the benchmark all use these.
struct PlaneMapSettings {
  // Voxel filter and statistical outlier removal.
  double voxel_size_m = 0.05;
  int outlier_neighbours = 8;
  double outlier_stddev = 2.0;
  // Normals and normal-based region growing.
  double normal_radius_m = 0.10;
  double smoothness_angle_deg = 5.0;
  double max_curvature = 0.05;
  int min_region_voxels = 40;
  // RANSAC per region, then a least-squares refit on its inliers.
  double ransac_distance_m = 0.03;
  int ransac_iterations = 200;
  // Merging coplanar regions into one plane.
  double merge_angle_deg = 2.0;
  double merge_offset_m = 0.04;
  // Concave hull (of the points projected onto the plane) and Douglas–Peucker.
  double hull_cell_m = 0.05;
  double closing_gap_m = 0.15;  // sampling gaps narrower than this are closed; openings wider stay holes
  double simplify_tolerance_m = 0.03;
  double min_plane_area_m2 = 0.25;
  // A scan is re-inserted when the pose graph moved it more than either of these.
  double pose_follow_m = 0.002;
  double pose_follow_deg = 0.02;

  // The first violation, worded with its field, range and unit; nullopt when every field is in range.
  std::optional<std::string> Validate() const;
};

}  // namespace vantage::thermal_model
