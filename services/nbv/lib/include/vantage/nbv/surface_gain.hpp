#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vantage/nbv/gain.hpp"
#include "vantage/nbv/occupancy_map.hpp"
#include "vantage/nbv/voxel_grid.hpp"

namespace vantage::nbv {

// Vantage's gain: what a scan adds to the surface model, not only to the occupancy map. A surface counts as
// captured when points lie within `coverage_distance_m` of all of it, so how densely a scan samples a surface
// (range and incidence, for the scanner's angular step) matters as much as whether it sees it at all.
struct SurfaceGainSettings {
  GainSettings rays;
  double scan_step_deg = 0.25;        // the real scanner's angular step (horizontal and vertical)
  double coverage_distance_m = 0.02;  // a surface point counts as captured within this of a measured point
  double min_incidence_cos = 0.1;     // grazier than this, a surface is not sampled usefully
  double unknown_assumed_cos = 0.7;   // incidence assumed for a surface hidden in an unknown voxel
  // An unknown voxel next to an occupied one (a frontier of a known surface) likely holds more of that surface: it
  // counts in full, and a ray passes it with this chance.
  double unknown_transmittance = 0.7;
  // Unknown space away from known surfaces (a room nobody has looked into yet) is mostly empty: a ray crosses it for
  // this mean distance before it meets a surface, so a voxel of edge e holds surface with chance 1 - exp(-e / path)
  // and passes the ray otherwise. Per metre, not per voxel, so the whole room behind a door counts at any resolution.
  double unknown_free_path_m = 8.0;
};

// The expected share of a surface patch a scan captures: the area within coverage distance of the scan's points,
// pi * d^2 per point, over the area per point, (r * step)^2 / cos(incidence); 1 at most.
double SamplingQuality(double range_m, double incidence_cos, const SurfaceGainSettings& settings);

// Per occupied voxel and per face side (the axis and sign of the face's outward normal, 6 sides), the share of that
// surface the map's scans have captured so far: 1 - prod(1 - quality of each scan).
struct SurfaceField {
  std::vector<float> captured;  // 6 per voxel of the grid, 0 for voxels that are not occupied
  // Unknown voxels a scan had in clear sight (only free space before them, within its range and field of view) and
  // still left unknown: surface no scan resolves (inside a solid, under sub-voxel clutter). They promise nothing.
  std::vector<std::uint8_t> stale;
  double captured_s = 0.0;  // time spent on each part, for the benchmark
  double stale_s = 0.0;
  float At(std::size_t voxel, int side) const { return captured[6 * voxel + static_cast<std::size_t>(side)]; }
};

// Estimates the field from the viewpoints of the scans the map was built from; `directions` are the rays stale
// unknown voxels are looked for along (RayDirections over the widest field of view).
SurfaceField EstimateSurfaceField(const VoxelGrid& grid, const std::vector<ScanViewpoint>& scans,
                                  const SurfaceGainSettings& settings);

struct SurfaceView {
  ViewEstimate base;          // BIMBot's distinct unknown-voxel count and the registrability figures
  double surface_gain = 0.0;  // sum over visible occupied faces of quality * (1 - captured): better samples
  double unknown_gain = 0.0;  // expected surface in unknown voxels: frontier voxels (next to occupied ones) in
                              // full, the rest by the chance they hold surface, each by the chance the ray reaches
                              // it, and quality
  double value() const { return surface_gain + unknown_gain; }
};

SurfaceView EstimateSurfaceView(const VoxelGrid& grid, const SurfaceField& field, const Eigen::Vector3d& origin,
                                const std::vector<Eigen::Vector3f>& directions, const SurfaceGainSettings& settings,
                                GainScratch& scratch);
std::vector<SurfaceView> EstimateSurfaceViewsParallel(const VoxelGrid& grid, const SurfaceField& field,
                                                      const std::vector<Eigen::Vector3d>& origins,
                                                      const SurfaceGainSettings& settings);

}  // namespace vantage::nbv
