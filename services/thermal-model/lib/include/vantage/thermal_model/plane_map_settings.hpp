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
  // Incremental updates (plane_map_update.cpp). The tolerant mode below (exact_incremental false) is an experiment:
  // on lab it re-derived 35-60 % of the voxels per scan and still re-grew most regions, no faster. A TLS scan re-observes most of what the map holds, so an update that
  // re-derived every voxel whose sums changed would redo nearly the whole map each scan. A re-observed voxel keeps the
  // attributes it was derived with unless, since then, its centroid moved more than rederive_shift_m along its normal
  // (a tenth of the 3 cm RANSAC distance; a normal fitted over ~30 centroids tilts by a few hundredths of a degree) or
  // more than rederive_slide_m in all (across a surface a shift only resamples it; this is under the 2 cm step region
  // growing tolerates and the 1.25 cm spread floor of the outlier removal), its point count grew or shrank by more
  // than rederive_count_factor (its weight among neighbours that were re-observed as well), or its mean viewing
  // direction turned more than rederive_view_deg (under the normals' 60° same-side cone) or to the other side of its
  // normal. A re-derived voxel counts as changed for region growing only when its outlier verdict or seed status
  // flipped or its normal turned more than regrow_normal_deg (a tenth of smoothness_angle_deg). exact_incremental
  // re-derives all a change can reach instead: the planes then equal a build from scratch of the same scans, at
  // several times the cost.
  bool exact_incremental = true;
  double rederive_shift_m = 0.003;
  double rederive_slide_m = 0.015;
  double rederive_count_factor = 4.0;
  double rederive_view_deg = 45.0;
  double regrow_normal_deg = 0.5;

  // The first violation, worded with its field, range and unit; nullopt when every field is in range.
  std::optional<std::string> Validate() const;
};

}  // namespace vantage::thermal_model
