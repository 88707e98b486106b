#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval/sampled_surface.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::eval {

struct ThermalScoreSettings {
  // A thermal point is judged against the true temperature of the nearest surface sample within this distance.
  double max_truth_distance_m = 0.05;
  // A visible structural sample counts as sensed when a thermal point lies this near (the thermal cloud's 5 cm
  // voxels: a voxel's mean point is within its cube's half-diagonal, 4.3 cm, of any sample inside it, plus the
  // sample spacing).
  double sensed_distance_m = 0.08;
};

// The thermal cloud against the simulator's true surface temperatures (issue 11, must-show 2).
struct ThermalScore {
  std::size_t points = 0;  // thermal points given
  std::size_t judged = 0;  // of which had a surface sample within max_truth_distance_m
  double median_error_k = 0.0;
  double p95_error_k = 0.0;
  double max_error_k = 0.0;
  double mean_signed_error_k = 0.0;  // measured minus true: a calibration or vignetting bias shows here
  double visible_structural_area_m2 = 0.0;
  double sensed_visible_structural_area_m2 = 0.0;
  double sensed_share = 0.0;  // their ratio
};

// `points_world` with `temperature_c` one each; `visible` one flag per sample of `surface` (empty: every sample).
ThermalScore ScoreThermal(const sim::World& world, const SampledSurface& surface,
                          const std::vector<std::uint8_t>& visible, const std::vector<Eigen::Vector3d>& points_world,
                          const std::vector<float>& temperature_c, const ThermalScoreSettings& settings = {});

// An anomaly by its centre and ΔT (world frame), planted or reported.
struct AnomalyPoint {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double delta_k = 0.0;
};

// Each planted anomaly against the nearest reported one of the same sign (issue 11, must-show 3: within 0.2 m, ΔT
// within 0.5 K); `false_reports` counts the reported ones no planted one claimed within `max_distance_m`.
struct AnomalyMatch {
  bool found = false;
  double centre_distance_m = 0.0;
  double delta_k_error = 0.0;  // reported minus planted
};
struct AnomalyScore {
  std::vector<AnomalyMatch> planted;  // one per planted anomaly, in its order
  std::size_t found = 0;
  std::size_t false_reports = 0;
};
AnomalyScore MatchAnomalies(const std::vector<AnomalyPoint>& planted, const std::vector<AnomalyPoint>& reported,
                            double max_distance_m = 0.5);

}  // namespace vantage::eval
