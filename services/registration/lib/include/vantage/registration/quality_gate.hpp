#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/registration/icp.hpp"

namespace vantage::registration {

// The figures of v1::RegistrationQuality, as plain data.
struct RegistrationQuality {
  double fitness = 0.0;        // inlier share at the final correspondence radius
  double inlier_rmse_m = 0.0;  // point-to-plane RMSE of those inliers
  double overlap = 0.0;        // share of scan points with a map neighbour within the first radius
  int iterations = 0;
  double time_s = 0.0;
  bool passed = false;
  std::string reason;  // why the gate failed; empty when passed
  // Smallest eigenvalue of the point-to-plane Hessian per inlier: near zero when some motion is unobservable
  // (a featureless corridor along its axis).
  double min_hessian_eigenvalue = 0.0;
  // The point-to-plane Gauss–Newton Hessian at the final pose, summed over the inliers, for a left perturbation of
  // the scan pose in the map frame ([rotation, translation]); divided by the residual variance it is the information
  // matrix of the registered pose (pose-graph edges).
  Eigen::Matrix<double, 6, 6> hessian = Eigen::Matrix<double, 6, 6>::Zero();
  std::size_t inliers = 0;
};

// A scan that sees much new space (through a door into the next large room) overlaps the map in only a part of its
// points; that part registers as well as any when it is well conditioned, which the eigenvalue and RMSE tests check.
// So the shares of the whole scan are low bars; what must be high is the share of the overlapping points that end up
// inliers: a scan misaligned, or of mostly outliers, leaves most of its overlap off the map's surfaces (0.31 for 90 %
// outliers, against 0.42 to 0.83 for correct views into new rooms of the basement, measured to under a millimetre).
struct QualityGateSettings {
  double min_fitness = 0.05;
  double max_inlier_rmse_m = 0.006;
  double min_overlap = 0.1;
  double min_inliers_of_overlap = 0.38;  // fitness / overlap
  double min_hessian_eigenvalue = 0.01;
  // A scan aligned much farther from its prior than odometry errs (BIMBot: 20–40 cm and a few degrees per leg) more
  // likely fits a wrong but alike structure — a bare symmetric room a quarter turn off fits perfectly — than the
  // prior was that wrong: such a scan is rescanned, not merged.
  double max_prior_translation_m = 1.0;
  double max_prior_rotation_deg = 20.0;
  // From the data: the map's surface noise σ (SurfaceNoiseM). No ICP stage, and not the inlier radius, goes below
  // noise_radius_factor · σ: a radius inside the noise keeps only the points whose noise happens to agree with the
  // current pose, which biases the fit and makes a correct registration look like a poor one (KITTI's Velodyne,
  // σ ≈ 1–2 cm, against a 1 cm final radius tuned to a millimetre-noise TLS). The RMSE bar is the larger of the one
  // above and max_rmse_of_noise · σ.
  double noise_radius_factor = 3.0;
  double max_rmse_of_noise = 1.5;
  std::size_t noise_samples = 2000;
};

// Measures fitness, RMSE, overlap and the Hessian's smallest eigenvalue of `source` (scanner frame) at `pose`.
RegistrationQuality MeasureQuality(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target,
                                   const Eigen::Isometry3d& pose, double final_radius_m, double first_radius_m);

// The noise of the target's surfaces: over up to `samples` points spread through it, the residuals of each one's
// nearest neighbours to its fitted plane (its normal), as a robust σ (1.4826 · median absolute residual). 0 when the
// target has no normals.
double SurfaceNoiseM(const IcpTarget& target, std::size_t samples);

// Sets `passed` and `reason` from the thresholds (every failed test is named, separated by "; ").
void ApplyGate(const QualityGateSettings& settings, RegistrationQuality& quality);

}  // namespace vantage::registration
