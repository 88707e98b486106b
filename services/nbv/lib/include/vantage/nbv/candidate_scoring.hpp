#pragma once

#include "vantage/nbv/down_projection.hpp"
#include "vantage/nbv/gain.hpp"
#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/path.hpp"
#include "vantage/nbv/plan_next_view.hpp"
#include "vantage/nbv/surface_gain.hpp"
#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

// What every candidate of one plan is judged against (read-only, shared by the parallel gain evaluation).
struct ScoringContext {
  const VoxelGrid& voxels;
  const Grid2D& grid;
  const DistanceField& field;  // path lengths from the robot's cell
  Eigen::Vector2d robot_xy;
  const NbvSettings& settings;
};

GainSettings GainSettingsOf(const NbvSettings& settings);
SurfaceGainSettings SurfaceGainSettingsOf(const NbvSettings& settings);

// The cells as candidates before any strategy judges them: position and path length, and the scanner's origin there
// (the cell centre at scanner height), from which the gain's rays are cast.
struct PlacedCandidates {
  std::vector<Eigen::Vector3d> origins;
  std::vector<ScoredCandidate> candidates;
};
PlacedCandidates PlaceCandidates(const ScoringContext& context, const std::vector<std::size_t>& cells);

}  // namespace vantage::nbv
