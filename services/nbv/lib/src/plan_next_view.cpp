#include "vantage/nbv/plan_next_view.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "vantage/nbv/candidate_scoring.hpp"
#include "vantage/nbv/candidates.hpp"
#include "vantage/nbv/connectivity.hpp"
#include "vantage/nbv/path.hpp"
#include "vantage/nbv/stopping.hpp"
#include "vantage/nbv/strategy.hpp"

namespace vantage::nbv {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point& since) {
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - since).count();
  since = now;
  return seconds;
}

const auto kByScore = [](const ScoredCandidate& a, const ScoredCandidate& b) { return a.score > b.score; };

}  // namespace

NbvPlan PlanNextView(const OccupancyMap& map, const PlanarPose& robot_pose, const NbvSettings& settings) {
  const auto started = std::chrono::steady_clock::now();
  auto lap = started;
  if (std::abs(map.resolution_m() - settings.resolution_m) > 1e-9) {
    throw std::invalid_argument("map resolution differs from settings.resolution_m; call SetResolution first");
  }
  NbvPlan plan;
  plan.scanner_height_m = settings.scanner_height_m;
  plan.next_pose = robot_pose;
  plan.strategy = settings.strategy;
  plan.resolution_m = settings.resolution_m;
  plan.fov_min_deg = settings.fov_min_deg;
  plan.fov_max_deg = settings.fov_max_deg;
  const auto finish = [&](StopDecision decision) {
    plan.stop = decision.stop;
    plan.stop_reason = decision.reason;
    plan.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return plan;
  };

  // Lines 1-4: the occupancy map holds every registered scan, inserted from its scanner centre (OccupancyMap).
  // Vantage bounds everything that follows to the region grown from sensed space, read into a dense snapshot.
  plan.region_of_interest = map.ComputeRegionOfInterest();
  if (plan.region_of_interest.empty())
    return finish({true, "the map is empty: no scan has sensed any space to plan in"});
  const VoxelGrid voxels = map.Snapshot(plan.region_of_interest);
  plan.unknown_voxels = voxels.CountState(VoxelState::kUnknown);
  plan.timings.snapshot_s = SecondsSince(lap);

  // Line 5: down-project the floor..ceiling slice to 2D and inflate obstacles by the footprint plus safety margin.
  const OccupancyMapSettings& map_settings = map.settings();
  plan.grid = DownProject(
      voxels, map.obstacle_cells(), map_settings.obstacle_cell_m,
      {map_settings.obstacle_min_z_m, map_settings.obstacle_max_z_m, settings.robot_radius_m + settings.safety_margin_m,
       settings.robot_half_width_m + settings.safety_margin_m});
  const Grid2D& grid = plan.grid;

  // Connectivity map: the cells reachable from the robot's (current scan position's) cell.
  const std::optional<Eigen::Vector2i> start =
      StartCell(grid, {robot_pose.x, robot_pose.y}, settings.start_search_radius_m);
  if (!start) {
    return finish(DecideStopWithoutCandidates(map.scan_count(), settings.max_scans, settings.start_search_radius_m));
  }
  const std::vector<std::size_t> reachable = ReachableCells(grid, *start);
  plan.reachable_cells = reachable.size();
  // Path lengths to every reachable cell: measured along the way the robot can drive.
  const DistanceField field = Dijkstra(grid, *start, settings.narrow_cost_factor);
  plan.timings.grid_s = SecondsSince(lap);

  // The strategy judges the candidates from here on (kVantage: by what they add to the surface captured so far).
  const std::unique_ptr<PlanningStrategy> strategy = MakeStrategy(settings);
  strategy->Prepare(voxels, map.Viewpoints(), plan);
  plan.timings.surface_field_s = SecondsSince(lap);
  const ScoringContext context{voxels, grid, field, Eigen::Vector2d(robot_pose.x, robot_pose.y), settings};
  strategy->Locate(context, plan);

  // Lines 6-11: the gain of each candidate, coarse to fine: a sub-grid of the reachable roofed cells first, then
  // the fine cells around the best few.
  CandidateCells candidates(voxels, grid, settings, *strategy);
  std::vector<ScoredCandidate> scored = strategy->Score(context, candidates.Coarse(reachable, *start));
  std::sort(scored.begin(), scored.end(), kByScore);
  plan.timings.coarse_s = SecondsSince(lap);
  const std::vector<ScoredCandidate> refined = strategy->Score(context, candidates.AroundBest(scored, field));
  plan.timings.refine_s = SecondsSince(lap);
  scored.insert(scored.end(), refined.begin(), refined.end());
  std::sort(scored.begin(), scored.end(), kByScore);
  plan.candidates_evaluated = scored.size();
  plan.top_candidates.assign(scored.begin(), scored.begin() + static_cast<long>(std::min<std::size_t>(
                                                                  scored.size(), settings.top_candidates_reported)));

  // Stopping criterion, on the most any reachable scan could still add.
  for (const ScoredCandidate& scored_candidate : scored) {
    plan.gain = std::max(plan.gain, scored_candidate.gain);
    plan.best_unknown_gain = std::max(plan.best_unknown_gain, scored_candidate.unknown_gain);
  }
  const StopDecision decision = DecideStop(strategy->StopReason(scored, plan), map.scan_count(), settings.max_scans);
  if (decision.stop) return finish(decision);

  // Line 12: the next scan position, and the path to it over the inflated grid.
  const ScoredCandidate& best = strategy->Choose(scored, plan, map.scan_count());
  plan.gain = best.gain;
  plan.path = SimplifyPath(grid, TracePath(grid, field, grid.CellAt(best.xy)));
  plan.path_length_m = PathLength(plan.path);
  plan.next_pose.x = best.xy.x();
  plan.next_pose.y = best.xy.y();
  if (plan.path.size() >= 2) {
    const Eigen::Vector2d last_leg = plan.path.back() - plan.path[plan.path.size() - 2];
    plan.next_pose.yaw_rad = std::atan2(last_leg.y(), last_leg.x());
  }
  return finish({});
}

}  // namespace vantage::nbv
