#include "vantage/registration/refine_poses.hpp"

#include <algorithm>
#include <memory>

#include "vantage/geometry/voxel_key.hpp"
#include "vantage/registration/quality_gate.hpp"

namespace vantage::registration {

std::unique_ptr<IcpTarget> PairTarget(const CombinedMap& map, const std::string& scan_id) {
  const MapScan& scan = map.Get(scan_id);
  return std::make_unique<IcpTarget>(scan.points, scan.normals, map.settings().voxel_m, NormalSettings{},
                                     /*normals_face_scanners=*/true);
}

bool MeasurePair(const CombinedMap& map, const std::string& from, const std::string& to, const IcpTarget& to_target,
                 const RefinementSettings& settings, PairEdge& edge) {
  const MapScan& source_scan = map.Get(from);
  const MapScan& target_scan = map.Get(to);
  if ((target_scan.pose.translation() - source_scan.pose.translation()).norm() > settings.max_pair_distance_m) {
    return false;
  }
  // The source goes back into its scanner frame, where ICP expects it.
  const Eigen::Isometry3d to_scanner = source_scan.pose.inverse();
  std::vector<Eigen::Vector3d> source;
  source.reserve(source_scan.points.size());
  for (const Eigen::Vector3d& p : source_scan.points) source.push_back(to_scanner * p);
  const IcpResult icp = AlignCoarseToFine(source, to_target, source_scan.pose, settings.icp);
  if (!icp.ok) return false;
  // The figures on the last stage's sampling, as the registration gate takes them: every map point of a scan (hundreds
  // of thousands) cost more than the pair's ICP.
  const std::vector<Eigen::Vector3d> sampled = VoxelSample(source, settings.icp.stages.back().source_voxel_m);
  const RegistrationQuality quality = MeasureQuality(sampled, to_target, icp.pose, settings.icp.stages.back().radius_m,
                                                     settings.icp.stages.front().radius_m);
  // Overlap is judged against the smaller scan, so a small scan wholly inside a large one still pairs; the inliers of
  // the sampling stand for their share of all the source's points.
  const double smaller = static_cast<double>(std::min(source.size(), target_scan.points.size()));
  const double inliers = quality.fitness * static_cast<double>(source.size());
  const double shared = inliers / std::max(1.0, smaller);
  if (shared < settings.min_pair_fitness || quality.min_hessian_eigenvalue < settings.min_pair_hessian_eigenvalue) {
    return false;
  }
  const double sigma_m = std::max(settings.min_noise_sigma_m, quality.inlier_rmse_m);
  edge.from = from;
  edge.to = to;
  // ICP placed `from` (at icp.pose) with `to` held at its pose: the measurement is T_from⁻¹ · T_to at that placement.
  edge.measured = icp.pose.inverse() * target_scan.pose;
  // The Hessian is for a left perturbation of `from`'s mission-frame pose: first into the frame of `from`, then, as
  // the graph wants it, into the frame of `to` (a right perturbation ξ_to of T_to moves the residual as ξ_from =
  // −Ad(measured)·ξ_to does).
  const Matrix6d in_from = Adjoint(icp.pose).transpose() * quality.hessian * Adjoint(icp.pose);
  const Matrix6d to_from = Adjoint(edge.measured);
  edge.information = to_from.transpose() * in_from * to_from / (sigma_m * sigma_m);
  edge.fitness = shared;
  edge.inlier_rmse_m = quality.inlier_rmse_m;
  return true;
}

RefinedPoses RefinePoses(const CombinedMap& map, PairEdgeCache& cache, const RefinementSettings& settings,
                         const std::vector<std::string>& scan_ids) {
  RefinedPoses refined;
  refined.scan_ids = scan_ids.empty() ? map.ScanIds() : scan_ids;
  std::map<std::string, std::size_t> index;
  for (const std::string& id : refined.scan_ids) {
    index[id] = refined.poses.size();
    refined.poses.push_back(map.Get(id).pose);
  }
  std::vector<PoseGraphEdge> edges;
  for (std::size_t j = 1; j < refined.scan_ids.size(); ++j) {
    const std::string& to = refined.scan_ids[j];
    std::unique_ptr<IcpTarget> target;  // built when a pair first needs it
    for (std::size_t i = 0; i < j; ++i) {
      const std::string& from = refined.scan_ids[i];
      auto found = cache.find({from, to});
      if (found == cache.end()) {
        if (!target) target = PairTarget(map, to);
        PairEdge edge;
        // A pair that does not overlap is remembered too (as an edge without information), so it is not retried.
        if (!MeasurePair(map, from, to, *target, settings, edge)) {
          edge.from = from;
          edge.to = to;
          edge.information.setZero();
        }
        found = cache.emplace(std::make_pair(from, to), edge).first;
        ++refined.new_edges;
      }
      if (found->second.information.isZero()) continue;
      edges.push_back({index[from], index[to], found->second.measured, found->second.information});
    }
  }
  refined.edges = edges.size();
  const PoseGraphResult result = OptimizePoseGraph(refined.poses, edges, settings.graph);
  refined.poses = result.poses;
  refined.iterations = result.iterations;
  refined.initial_cost = result.initial_cost;
  refined.final_cost = result.final_cost;
  return refined;
}

}  // namespace vantage::registration
