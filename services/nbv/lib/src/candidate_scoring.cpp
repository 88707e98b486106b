#include "vantage/nbv/candidate_scoring.hpp"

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

PlacedCandidates PlaceCandidates(const ScoringContext& context, const std::vector<std::size_t>& cells) {
  PlacedCandidates placed;
  placed.origins.reserve(cells.size());
  for (std::size_t cell : cells) {
    const Eigen::Vector2d xy = context.grid.CentreOf(context.grid.CellOf(cell));
    placed.origins.emplace_back(xy.x(), xy.y(), context.settings.scanner_height_m);
  }
  placed.candidates.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    placed.candidates[i].xy = placed.origins[i].head<2>();
    placed.candidates[i].path_length_m = context.field.distance_m[cells[i]];
  }
  return placed;
}

}  // namespace vantage::nbv
