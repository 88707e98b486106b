#pragma once

#include <vector>

#include "vantage/nbv/down_projection.hpp"
#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/path.hpp"
#include "vantage/nbv/plan_next_view.hpp"
#include "vantage/nbv/surface_gain.hpp"

namespace vantage::nbv {

// What every candidate of one plan is judged against (read-only, shared by the parallel gain evaluation).
struct ScoringContext {
  const VoxelGrid& voxels;
  const Grid2D& grid;
  const DistanceField& field;   // path lengths from the robot's cell
  const SurfaceField* surface;  // kVantage only
  Eigen::Vector2d robot_xy;
  const NbvSettings& settings;
};

GainSettings GainSettingsOf(const NbvSettings& settings);
SurfaceGainSettings SurfaceGainSettingsOf(const NbvSettings& settings);

// Scores the given grid cells with the settings' strategy; one entry per cell, in order.
std::vector<ScoredCandidate> ScoreCells(const ScoringContext& context, const std::vector<std::size_t>& cells);

}  // namespace vantage::nbv
