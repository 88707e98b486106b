#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/registration/combined_map.hpp"
#include "vantage/registration/icp.hpp"
#include "vantage/registration/pose_graph.hpp"

namespace vantage::registration {

// Multi-scan refinement: a pose graph over every pair of overlapping scans (not only consecutive ones), so the error of
// one registration does not carry into the next.
struct RefinementSettings {
  // Pairs are registered from their already-registered poses, so the fine stages of the schedule suffice.
  // Tens of thousands of points pin a pair down to hundredths of a millimetre; more only cost time.
  IcpSettings icp{
      .stages = {{.radius_m = 0.05, .max_iterations = 20, .source_voxel_m = 0.06},
                 {.radius_m = 0.02, .max_iterations = 20, .source_voxel_m = 0.04},
                 {.radius_m = 0.01, .max_iterations = 20, .source_voxel_m = 0.04}},
      .capture_stages = {},
  };
  double max_pair_distance_m = 20.0;  // scanners farther apart are not paired (the registration crop radius)
  // A pair whose points overlap less than this share (of the smaller scan), or that is ill-conditioned, gives no edge.
  double min_pair_fitness = 0.1;
  double min_pair_hessian_eigenvalue = 0.01;  // per inlier, as the quality gate measures it
  double min_noise_sigma_m = 0.001;           // floor of the residual σ that scales an edge's information
  PoseGraphSettings graph;
};

// A registered pair: scan `to` aligned to scan `from`.
struct PairEdge {
  std::string from, to;
  Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();  // T_from⁻¹ · T_to
  Matrix6d information = Matrix6d::Identity();                 // frame of `to`
  double fitness = 0.0;
  double inlier_rmse_m = 0.0;
};

// A scan of the map as an ICP target.
std::unique_ptr<IcpTarget> PairTarget(const CombinedMap& map, const std::string& scan_id);

// Registers scan `from` against the later scan `to` (`to_target`), from their current poses, and states the result
// as the edge from → to; false when they do not overlap enough or the pair is degenerate. The later scan is the
// target so that a refinement after a new scan builds one kd-tree (the new scan's) for all its new pairs, not one
// per earlier scan.
bool MeasurePair(const CombinedMap& map, const std::string& from, const std::string& to, const IcpTarget& to_target,
                 const RefinementSettings& settings, PairEdge& edge);

// Edges already measured, by (from, to): a pair's relative pose does not depend on where the graph puts the two scans,
// so each pair is registered once, when its later scan arrives, and kept until either scan is replaced.
using PairEdgeCache = std::map<std::pair<std::string, std::string>, PairEdge>;

struct RefinedPoses {
  std::vector<std::string> scan_ids;  // the map's scans, first = the fixed reference
  std::vector<Eigen::Isometry3d> poses;
  std::size_t edges = 0;
  std::size_t new_edges = 0;  // pairs registered in this call
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
};

// Registers every not-yet-measured pair of overlapping scans among `scan_ids` (all of the map's when empty; the first
// is fixed), then optimizes the graph. The map itself is not changed: callers move its scans with SetPose.
RefinedPoses RefinePoses(const CombinedMap& map, PairEdgeCache& cache, const RefinementSettings& settings = {},
                         const std::vector<std::string>& scan_ids = {});

}  // namespace vantage::registration
