#include "vantage/nbv/plan_next_view.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <unordered_set>

#include "vantage/nbv/connectivity.hpp"
#include "vantage/nbv/gain.hpp"
#include "vantage/nbv/path.hpp"
#include "vantage/nbv/stopping.hpp"

namespace vantage::nbv {
namespace {

GainSettings GainSettingsOf(const NbvSettings& settings) {
  return {settings.fov_min_deg, settings.fov_max_deg, settings.min_range_m, settings.max_range_m,
          settings.ray_step_deg};
}

// Scores the given cells (gain of a scan there, decayed by the path length to it) and appends them to `scored`.
void ScoreCells(const VoxelGrid& voxels, const Grid2D& grid, const DistanceField& field,
                const std::vector<std::size_t>& cells, const NbvSettings& settings,
                std::vector<ScoredCandidate>& scored) {
  std::vector<Eigen::Vector3d> origins;
  origins.reserve(cells.size());
  for (std::size_t cell : cells) {
    const Eigen::Vector2d xy = grid.CentreOf(grid.CellOf(cell));
    origins.emplace_back(xy.x(), xy.y(), settings.scanner_height_m);
  }
  const std::vector<ViewEstimate> views = EstimateViewsParallel(voxels, origins, GainSettingsOf(settings));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double path_length = field.distance_m[cells[i]];
    const double overlap = views[i].expected_overlap();
    double score = views[i].gain * std::exp(-settings.lambda_per_m * path_length);
    // Vantage: a view the scan could not be registered from is worth little, whatever it would reveal. The penalty
    // is steep but soft, so a map with no well-overlapping candidate still yields its most registrable view.
    if (overlap < settings.min_expected_overlap) score *= std::pow(overlap / settings.min_expected_overlap, 4);
    scored.push_back({origins[i].head<2>(), views[i].gain, path_length, score, overlap});
  }
}

}  // namespace

NbvPlan PlanNextView(const OccupancyMap& map, const PlanarPose& robot_pose, const NbvSettings& settings) {
  const auto started = std::chrono::steady_clock::now();
  if (std::abs(map.resolution_m() - settings.resolution_m) > 1e-9) {
    throw std::invalid_argument("map resolution differs from settings.resolution_m; call SetResolution first");
  }
  NbvPlan plan;
  plan.scanner_height_m = settings.scanner_height_m;
  plan.next_pose = robot_pose;
  const auto finish = [&](StopDecision decision) {
    plan.stop = decision.stop;
    plan.stop_reason = decision.reason;
    plan.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return plan;
  };

  // Lines 1-4: the occupancy map holds every registered scan, inserted from its scanner centre (OccupancyMap).
  // Vantage bounds everything that follows to the region grown from sensed space, read into a dense snapshot.
  plan.region_of_interest = map.ComputeRegionOfInterest();
  if (plan.region_of_interest.empty()) return finish({true, "empty map"});
  const VoxelGrid voxels = map.Snapshot(plan.region_of_interest);
  plan.unknown_voxels = voxels.CountState(VoxelState::kUnknown);

  // Line 5: down-project the floor..ceiling slice to 2D and inflate obstacles by the footprint plus safety margin.
  const OccupancyMapSettings& map_settings = map.settings();
  plan.grid = DownProject(voxels, map.obstacle_cells(), map_settings.obstacle_cell_m,
                          {map_settings.obstacle_min_z_m, map_settings.obstacle_max_z_m,
                           settings.robot_radius_m + settings.safety_margin_m});
  const Grid2D& grid = plan.grid;

  // Connectivity map: the cells reachable from the robot's (current scan position's) cell.
  const std::optional<Eigen::Vector2i> start =
      StartCell(grid, {robot_pose.x, robot_pose.y}, settings.start_search_radius_m);
  if (!start)
    return finish(DecideStop(std::nullopt, settings.stop_unknown_voxels, map.scan_count(), settings.max_scans));
  const std::vector<std::size_t> reachable = ReachableCells(grid, *start);
  plan.reachable_cells = reachable.size();
  // Path lengths to every reachable cell: the Dist of line 8, measured along the way the robot can drive.
  const DistanceField field = Dijkstra(grid, *start);

  // Lines 6-11: distance-adjusted information gain of each candidate, coarse to fine: a sub-grid of the reachable
  // cells first, then the fine cells around the best few.
  const int stride = std::max(1, static_cast<int>(std::lround(settings.candidate_spacing_m / grid.cell_m)));
  std::vector<std::size_t> coarse;
  for (std::size_t cell : reachable) {
    const Eigen::Vector2i xy = grid.CellOf(cell);
    if (xy.x() % stride == 0 && xy.y() % stride == 0) coarse.push_back(cell);
  }
  if (coarse.empty()) coarse.push_back(grid.Index(*start));
  std::vector<ScoredCandidate> scored;
  ScoreCells(voxels, grid, field, coarse, settings, scored);
  const auto by_score = [](const ScoredCandidate& a, const ScoredCandidate& b) { return a.score > b.score; };
  std::sort(scored.begin(), scored.end(), by_score);

  std::unordered_set<std::size_t> evaluated(coarse.begin(), coarse.end());
  std::vector<std::size_t> refine;
  const int half = stride / 2;
  const int refine_step = std::max(1, half);
  const std::size_t refine_count = std::min<std::size_t>(settings.refine_top_candidates, scored.size());
  for (std::size_t i = 0; i < refine_count && half > 0; ++i) {
    const Eigen::Vector2i centre = grid.CellAt(scored[i].xy);
    for (int dy = -half; dy <= half; dy += refine_step) {
      for (int dx = -half; dx <= half; dx += refine_step) {
        const Eigen::Vector2i cell = centre + Eigen::Vector2i(dx, dy);
        if (!grid.Contains(cell) || field.distance_m[grid.Index(cell)] == DistanceField::kUnreachable) continue;
        if (evaluated.insert(grid.Index(cell)).second) refine.push_back(grid.Index(cell));
      }
    }
  }
  ScoreCells(voxels, grid, field, refine, settings, scored);
  std::sort(scored.begin(), scored.end(), by_score);
  plan.candidates_evaluated = scored.size();
  plan.top_candidates.assign(scored.begin(), scored.begin() + static_cast<long>(std::min<std::size_t>(
                                                                  scored.size(), settings.top_candidates_reported)));

  // Stopping criterion, on the most any reachable scan could still resolve.
  std::uint32_t best_gain = 0;
  for (const ScoredCandidate& candidate : scored) best_gain = std::max(best_gain, candidate.gain);
  const StopDecision decision =
      DecideStop(best_gain, settings.stop_unknown_voxels, map.scan_count(), settings.max_scans);
  if (decision.stop) {
    plan.gain = best_gain;
    return finish(decision);
  }

  // Line 12: the next scan position, and the path to it over the inflated grid.
  const ScoredCandidate& best = scored.front();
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
