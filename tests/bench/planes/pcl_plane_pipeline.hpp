#pragma once

// PCL's plane pipeline (VoxelGrid, StatisticalOutlierRemoval, NormalEstimation, RegionGrowing, RANSAC per region,
// ProjectInliers, ConcaveHull) on a whole combined cloud: the benchmark's baseline, behind plain types so only
// pcl_plane_pipeline.cpp includes PCL (its segmentation and surface headers compile slowly, DESIGN §9).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/plane_map_settings.hpp"

namespace vantage::bench {

// The same parameters the plane map uses, in PCL's terms.
struct PclPipelineSettings {
  double voxel_size_m = 0.05;
  int outlier_neighbours = 8;
  double outlier_stddev = 2.0;
  double normal_radius_m = 0.15;
  int region_neighbours = 30;  // RegionGrowing grows over k nearest neighbours, not a radius
  double smoothness_angle_deg = 5.0;
  double max_curvature = 0.05;
  int min_region_points = 40;
  double ransac_distance_m = 0.03;
  int ransac_iterations = 200;
  double hull_alpha_m = 0.1;  // ConcaveHull drops Delaunay triangles with a larger circumradius
  double min_plane_area_m2 = 0.25;
};
PclPipelineSettings PclSettingsFrom(const thermal_model::PlaneMapSettings& settings);

struct PclPipelineTimings {
  double voxel_s = 0.0, outliers_s = 0.0, normals_s = 0.0, regions_s = 0.0, polygons_s = 0.0, total_s = 0.0;
};

struct PclPipelineResult {
  std::vector<thermal_model::Plane> planes;  // labels left kOther: the caller labels them
  PclPipelineTimings timings;
  std::size_t voxels = 0;   // points after the voxel filter and the outlier removal
  std::size_t regions = 0;  // RegionGrowing's clusters
};

// The whole pipeline on points in the mission frame; each plane's normal is turned towards the scanner origin
// nearest its centroid (the side the surface was seen from).
PclPipelineResult RunPclPlanePipeline(const std::vector<Eigen::Vector3f>& mission_points,
                                      const std::vector<Eigen::Vector3d>& scanner_origins,
                                      const PclPipelineSettings& settings);

}  // namespace vantage::bench
