#include "vantage/nbv/plan_next_view.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <unordered_set>

#include "vantage/nbv/candidate_scoring.hpp"
#include "vantage/nbv/connectivity.hpp"
#include "vantage/nbv/path.hpp"
#include "vantage/nbv/stopping.hpp"

namespace vantage::nbv {
namespace {

// A scan position must lie inside the building: under a sensed roof (an occupied voxel above the scanner in the
// cell's column). Free floor seen through a window or an open gate has none, so the robot is never sent outside.
bool Roofed(const VoxelGrid& voxels, const Eigen::Vector2d& xy, double scanner_height_m) {
  const Eigen::Vector3i low = voxels.VoxelAt({xy.x(), xy.y(), scanner_height_m});
  if (low.x() < 0 || low.y() < 0 || low.x() >= voxels.size.x() || low.y() >= voxels.size.y()) return false;
  for (int z = std::max(low.z(), 0); z < voxels.size.z(); ++z) {
    if (voxels.At({low.x(), low.y(), z}) == VoxelState::kOccupied) return true;
  }
  return false;
}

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
  if (plan.region_of_interest.empty()) return finish({true, "empty map"});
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
  if (!start) return finish(DecideStop(std::nullopt, 0.0, "", map.scan_count(), settings.max_scans));
  const std::vector<std::size_t> reachable = ReachableCells(grid, *start);
  plan.reachable_cells = reachable.size();
  // Path lengths to every reachable cell: measured along the way the robot can drive.
  const DistanceField field = Dijkstra(grid, *start, settings.narrow_cost_factor);
  plan.timings.grid_s = SecondsSince(lap);

  // kVantage judges candidates by what they add to the surface the scans have captured so far.
  std::optional<SurfaceField> surface;
  if (settings.strategy == Strategy::kVantage) {
    surface = EstimateSurfaceField(voxels, map.Viewpoints(), SurfaceGainSettingsOf(settings));
    for (float captured : surface->captured) plan.captured_faces += captured;
    plan.timings.captured_s = surface->captured_s;
    plan.timings.stale_s = surface->stale_s;
  }
  plan.timings.surface_field_s = SecondsSince(lap);
  const ScoringContext context{
      voxels, grid, field, surface ? &*surface : nullptr, Eigen::Vector2d(robot_pose.x, robot_pose.y), settings};

  // Lines 6-11: the gain of each candidate, coarse to fine: a sub-grid of the reachable roofed cells first, then
  // the fine cells around the best few.
  const int stride = std::max(1, static_cast<int>(std::lround(settings.candidate_spacing_m / grid.cell_m)));
  const std::vector<ScanViewpoint> viewpoints = map.Viewpoints();
  const auto candidate = [&](std::size_t cell) {
    const Eigen::Vector2d xy = grid.CentreOf(grid.CellOf(cell));
    if (grid.clear[cell] == 0 || !Roofed(voxels, xy, settings.scanner_height_m)) return false;
    for (const Eigen::Vector2d& blocked : settings.blocked_targets)
      if ((blocked - xy).norm() < settings.blocked_radius_m) return false;
    if (settings.strategy != Strategy::kVantage) return true;
    for (const ScanViewpoint& viewpoint : viewpoints)
      if ((viewpoint.origin.head<2>() - xy).norm() < settings.revisit_radius_m) return false;
    return true;
  };
  std::vector<std::size_t> coarse;
  for (std::size_t cell : reachable) {
    const Eigen::Vector2i xy = grid.CellOf(cell);
    if (xy.x() % stride == 0 && xy.y() % stride == 0 && candidate(cell)) coarse.push_back(cell);
  }
  if (coarse.empty()) coarse.push_back(grid.Index(*start));
  std::vector<ScoredCandidate> scored = ScoreCells(context, coarse);
  std::sort(scored.begin(), scored.end(), kByScore);
  plan.timings.coarse_s = SecondsSince(lap);

  std::unordered_set<std::size_t> evaluated(coarse.begin(), coarse.end());
  std::vector<std::size_t> refine;
  const int half = stride / 2;
  const int refine_step = std::max(1, half);
  const std::size_t refine_count = std::min<std::size_t>(settings.refine_top_candidates, scored.size());
  for (std::size_t i = 0; i < refine_count && half > 0 && settings.strategy != Strategy::kRandom; ++i) {
    const Eigen::Vector2i centre = grid.CellAt(scored[i].xy);
    for (int dy = -half; dy <= half; dy += refine_step) {
      for (int dx = -half; dx <= half; dx += refine_step) {
        const Eigen::Vector2i cell = centre + Eigen::Vector2i(dx, dy);
        if (!grid.Contains(cell) || field.distance_m[grid.Index(cell)] == DistanceField::kUnreachable) continue;
        if (!candidate(grid.Index(cell))) continue;
        if (evaluated.insert(grid.Index(cell)).second) refine.push_back(grid.Index(cell));
      }
    }
  }
  const std::vector<ScoredCandidate> refined = ScoreCells(context, refine);
  plan.timings.refine_s = SecondsSince(lap);
  scored.insert(scored.end(), refined.begin(), refined.end());
  std::sort(scored.begin(), scored.end(), kByScore);
  plan.candidates_evaluated = scored.size();
  plan.top_candidates.assign(scored.begin(), scored.begin() + static_cast<long>(std::min<std::size_t>(
                                                                  scored.size(), settings.top_candidates_reported)));

  // Stopping criterion, on the most any reachable scan could still add.
  std::uint32_t best_gain = 0;
  double best_value = 0.0;
  for (const ScoredCandidate& scored_candidate : scored) {
    best_gain = std::max(best_gain, scored_candidate.gain);
    best_value = std::max(best_value, scored_candidate.value);
    plan.best_unknown_gain = std::max(plan.best_unknown_gain, scored_candidate.unknown_gain);
  }
  plan.gain = best_gain;
  const bool surface_stop = settings.strategy == Strategy::kVantage;
  plan.best_value = surface_stop ? best_value : best_gain;
  plan.stop_threshold = surface_stop ? settings.stop_surface_fraction * plan.captured_faces
                                     : static_cast<double>(settings.stop_unknown_voxels);
  if (surface_stop && settings.stop_window_m > 0.0) {
    // The view that adds the most for the surface captured around it decides (at least the paper's threshold).
    const CapturedNearby nearby(voxels, surface->captured);
    double best_ratio = -1.0;
    for (const ScoredCandidate& c : scored) {
      const double threshold = std::max(settings.stop_surface_fraction * nearby.Around(c.xy, settings.stop_window_m),
                                        static_cast<double>(settings.stop_unknown_voxels));
      if (c.value / threshold > best_ratio) {
        best_ratio = c.value / threshold;
        plan.best_value = c.value;
        plan.stop_threshold = threshold;
      }
    }
  }
  StopDecision decision =
      DecideStop(plan.best_value, plan.stop_threshold, surface_stop ? "stop_surface_fraction" : "stop_unknown_voxels",
                 map.scan_count(), settings.max_scans);
  // While some view would still open unexplored space (a room behind a door), the phase goes on, to the best of those
  // views: exploring first and finishing the surfaces after saves driving back and forth, and one view through a
  // door sees only part of the room it opens, so its one-scan gain undervalues it.
  const double explore_faces = settings.explore_unknown_m2 / (settings.resolution_m * settings.resolution_m);
  const bool capped = settings.max_scans > 0 && map.scan_count() >= settings.max_scans;
  const bool exploring = surface_stop && !capped && explore_faces > 0.0 && plan.best_unknown_gain >= explore_faces;
  if (exploring) decision = {};
  if (decision.stop) return finish(decision);

  // Line 12: the next scan position (kRandom: any coarse candidate), and the path to it over the inflated grid.
  ScoredCandidate best = scored.front();
  if (exploring) {
    best = *std::find_if(scored.begin(), scored.end(),
                         [&](const ScoredCandidate& c) { return c.unknown_gain >= explore_faces; });
  }
  if (settings.strategy == Strategy::kRandom) {
    std::mt19937_64 random(settings.random_seed * 1000003u + map.scan_count());
    best = scored[std::uniform_int_distribution<std::size_t>(0, scored.size() - 1)(random)];
  }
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
