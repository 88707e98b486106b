#include "vantage/nbv/candidate_scoring.hpp"

#include <algorithm>
#include <cmath>

namespace vantage::nbv {

GainSettings GainSettingsOf(const NbvSettings& settings) {
  return {settings.fov_min_deg, settings.fov_max_deg,  settings.min_range_m,
          settings.max_range_m, settings.ray_step_deg, settings.ray_spacing_range_m};
}

SurfaceGainSettings SurfaceGainSettingsOf(const NbvSettings& settings) {
  SurfaceGainSettings surface;
  surface.rays = GainSettingsOf(settings);
  surface.scan_step_deg = settings.scan_step_deg;
  surface.coverage_distance_m = settings.coverage_distance_m;
  surface.unknown_transmittance = settings.unknown_transmittance;
  surface.unknown_free_path_m = settings.unknown_free_path_m;
  return surface;
}

std::vector<ScoredCandidate> ScoreCells(const ScoringContext& context, const std::vector<std::size_t>& cells) {
  const NbvSettings& settings = context.settings;
  std::vector<Eigen::Vector3d> origins;
  origins.reserve(cells.size());
  for (std::size_t cell : cells) {
    const Eigen::Vector2d xy = context.grid.CentreOf(context.grid.CellOf(cell));
    origins.emplace_back(xy.x(), xy.y(), settings.scanner_height_m);
  }
  std::vector<ScoredCandidate> scored(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    scored[i].xy = origins[i].head<2>();
    scored[i].path_length_m = context.field.distance_m[cells[i]];
  }

  if (settings.strategy == Strategy::kVantage) {
    const std::vector<SurfaceView> views =
        EstimateSurfaceViewsParallel(context.voxels, *context.surface, origins, SurfaceGainSettingsOf(settings));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      ScoredCandidate& candidate = scored[i];
      candidate.gain = views[i].base.gain;
      candidate.surface_gain = views[i].surface_gain;
      candidate.unknown_gain = views[i].unknown_gain;
      candidate.value = views[i].value();
      candidate.expected_overlap = views[i].base.expected_overlap();
      candidate.distance_m = candidate.path_length_m;
      candidate.score = candidate.value * std::exp(-settings.lambda_per_m * candidate.distance_m);
      // A view the scan could not be registered from is worth little, whatever it would reveal. The penalty is
      // steep but soft, so a map with no well-overlapping candidate still yields its most registrable view.
      if (candidate.expected_overlap < settings.min_expected_overlap)
        candidate.score *= std::pow(candidate.expected_overlap / settings.min_expected_overlap, 4);
    }
    return scored;
  }

  // kBimbot (and kRandom, which only uses the gain to decide when to stop): Algorithm 2, lines 8-9.
  const std::vector<ViewEstimate> views = EstimateViewsParallel(context.voxels, origins, GainSettingsOf(settings));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ScoredCandidate& candidate = scored[i];
    candidate.gain = views[i].gain;
    candidate.value = views[i].gain;
    candidate.expected_overlap = views[i].expected_overlap();
    candidate.distance_m = (candidate.xy - context.robot_xy).norm();
    candidate.score = candidate.value * std::exp(-settings.lambda_per_m * candidate.distance_m);
  }
  return scored;
}

}  // namespace vantage::nbv
