#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/down_projection.hpp"
#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/occupancy_map.hpp"

namespace vantage::nbv {

struct PlanarPose {
  double x = 0.0;
  double y = 0.0;
  double yaw_rad = 0.0;
};

struct ScoredCandidate {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  std::uint32_t gain = 0;
  double path_length_m = 0.0;
  double score = 0.0;  // gain * exp(-lambda * path length), lowered when the view would overlap the map too little
  double expected_overlap = 0.0;
};

struct NbvPlan {
  bool stop = false;
  std::string stop_reason;
  PlanarPose next_pose;
  double scanner_height_m = 0.0;
  std::vector<Eigen::Vector2d> path;  // robot start cell .. next pose, corners only
  double path_length_m = 0.0;
  std::uint32_t gain = 0;
  std::uint64_t unknown_voxels = 0;             // in the region of interest, resolvable or not
  std::vector<ScoredCandidate> top_candidates;  // best score first
  std::size_t candidates_evaluated = 0;
  std::size_t reachable_cells = 0;
  RegionOfInterest region_of_interest;
  Grid2D grid;  // the inflated down-projection the path was planned on
  double planning_time_s = 0.0;
};

// BIMBot Algorithm 2 (UFOMap-based NBV) on an OctoMap map, with Vantage's changes: distinct-voxel gain bounded to the
// region of interest, footprint inflation, path length instead of straight-line distance, parallel gain, a path.
// The map must already be at `settings.resolution_m` (see OccupancyMap::SetResolution).
NbvPlan PlanNextView(const OccupancyMap& map, const PlanarPose& robot_pose, const NbvSettings& settings);

}  // namespace vantage::nbv
