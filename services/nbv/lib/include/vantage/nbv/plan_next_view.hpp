#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/down_projection.hpp"
#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/occupancy_map.hpp"
#include "vantage/nbv/rooms.hpp"

namespace vantage::nbv {

struct PlanarPose {
  double x = 0.0;
  double y = 0.0;
  double yaw_rad = 0.0;
};

struct ScoredCandidate {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  std::uint32_t gain = 0;  // distinct unknown voxels a scan here would resolve (BIMBot's count)
  double value = 0.0;      // the strategy's gain: `gain` for kBimbot/kRandom, surface gain + unknown gain for kVantage
  double surface_gain = 0.0;  // kVantage's parts of `value`, in voxel faces
  double unknown_gain = 0.0;
  double path_length_m = 0.0;
  double distance_m = 0.0;  // what the decay used: path length (kVantage) or straight line (kBimbot)
  double score = 0.0;       // value * exp(-lambda * distance), lowered (kVantage) when the view would not register
  double expected_overlap = 0.0;
};

// Where a planning step's time went, for the benchmark (seconds).
struct PlanTimings {
  double snapshot_s = 0.0;       // region of interest and the dense snapshot of the octree
  double grid_s = 0.0;           // down-projection, connectivity and path lengths
  double surface_field_s = 0.0;  // kVantage: what the scans so far have captured ...
  double captured_s = 0.0;       // ... of it: the captured share per face
  double stale_s = 0.0;          // ... and the unknown voxels scans left unresolved in clear sight
  double coarse_s = 0.0;         // gain of the coarse candidates
  double refine_s = 0.0;         // gain of the fine cells around the best ones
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
  Strategy strategy = Strategy::kVantage;
  double resolution_m = 0.0;  // the map resolution planned at
  double fov_min_deg = 0.0;   // the field of view the next scan should be taken with (the planning one)
  double fov_max_deg = 0.0;
  double best_value = 0.0;         // the most any candidate would add (what stopping is decided on)
  double stop_threshold = 0.0;     // ... and the threshold it was compared with
  double captured_faces = 0.0;     // kVantage: surface captured so far, in voxel faces
  double best_unknown_gain = 0.0;  // kVantage: the most unexplored surface any view would open, in voxel faces
  // kNbts: the rooms and doors found in the map (rooms.hpp), per room its structural surface and what of it the
  // thermal scans so far have sensed (m²), the robot's room and the room planned in (-1: none, every room finished).
  std::vector<Door> doors;
  std::vector<double> room_structural_m2;
  std::vector<double> room_sensed_m2;
  int robot_room = -1;
  int target_room = -1;
  PlanTimings timings;
};

// BIMBot Algorithm 2 (UFOMap-based NBV) on an OctoMap map, with Vantage's changes: distinct-voxel gain bounded to the
// region of interest, footprint inflation, candidates only under a sensed roof, parallel gain, coarse-to-fine
// candidates, a path; the strategy decides the gain and the distance (see Strategy).
// The map must already be at `settings.resolution_m` (see OccupancyMap::SetResolution).
NbvPlan PlanNextView(const OccupancyMap& map, const PlanarPose& robot_pose, const NbvSettings& settings);

}  // namespace vantage::nbv
