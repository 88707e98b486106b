#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "vantage/geometry/statistics.hpp"
#include "vantage/thermal_model/anomalies.hpp"

namespace vantage::thermal_model {

namespace {

// σ of Gaussian noise from the median absolute deviation.
constexpr double kMadToSigma = 1.4826;
// Tukey's biweight constant for 95 % efficiency on Gaussian residuals.
constexpr double kTukey = 4.685;
constexpr int kIterations = 12;
// A floor under σ: noise-free synthetic planes would otherwise flag every rounding difference.
constexpr double kMinSigmaK = 0.02;

double RobustSigma(const std::vector<double>& residuals) {
  std::vector<double> absolute(residuals.size());
  const double centre = Median(residuals);
  for (std::size_t i = 0; i < residuals.size(); ++i) absolute[i] = std::abs(residuals[i] - centre);
  return std::max(kMinSigmaK, kMadToSigma * Median(std::move(absolute)));
}

struct Samples {
  std::vector<Eigen::Vector2d> uv;
  std::vector<double> temperature_c;
};

Samples SensedCells(const PlaneThermalMap& map) {
  Samples samples;
  for (int row = 0; row < map.rows; ++row) {
    for (int column = 0; column < map.columns; ++column) {
      const std::size_t index = map.Index(column, row);
      if (!map.Sensed(index)) continue;
      samples.uv.push_back(map.CellCentreUv(column, row));
      samples.temperature_c.push_back(map.cells[index].mean_c);
    }
  }
  return samples;
}

std::vector<double> Residuals(const Samples& samples, const ThermalBaseline& baseline) {
  std::vector<double> residuals(samples.uv.size());
  for (std::size_t i = 0; i < residuals.size(); ++i)
    residuals[i] = samples.temperature_c[i] - baseline.At(samples.uv[i]);
  return residuals;
}

// One iteratively reweighted least-squares step of T = offset + gradient·(u, v) with Tukey's biweight: cells far
// off the current baseline (the anomalies themselves) get no say in it.
bool ReweightedFit(const Samples& samples, const std::vector<double>& residuals, double sigma,
                   ThermalBaseline& baseline) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  const double limit = kTukey * sigma;
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    const double scaled = residuals[i] / limit;
    if (std::abs(scaled) >= 1.0) continue;
    const double weight = (1.0 - scaled * scaled) * (1.0 - scaled * scaled);
    const Eigen::Vector3d row(1.0, samples.uv[i].x(), samples.uv[i].y());
    normal += weight * row * row.transpose();
    right += weight * samples.temperature_c[i] * row;
  }
  const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
  if (solver.info() != Eigen::Success || std::abs(normal.determinant()) < 1e-9) return false;
  const Eigen::Vector3d solution = solver.solve(right);
  if (!solution.allFinite()) return false;
  baseline.offset_c = solution[0];
  baseline.gradient_k_per_m = solution.tail<2>();
  return true;
}

}  // namespace

// The median level first (robust to anomalies up to half the plane), then, if asked, a tilted plane by Tukey-IRLS so
// a wall warmer under the ceiling than at its foot is not one big anomaly.
std::optional<ThermalBaseline> FitBaseline(const PlaneThermalMap& map, const AnomalySettings& settings) {
  const Samples samples = SensedCells(map);
  if (samples.uv.size() < settings.min_plane_cells) return std::nullopt;
  ThermalBaseline baseline;
  baseline.offset_c = Median(samples.temperature_c);
  std::vector<double> residuals = Residuals(samples, baseline);
  baseline.sigma_k = RobustSigma(residuals);
  if (!settings.linear_baseline) return baseline;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    ThermalBaseline next = baseline;
    if (!ReweightedFit(samples, residuals, baseline.sigma_k, next)) break;
    residuals = Residuals(samples, next);
    next.sigma_k = RobustSigma(residuals);
    const bool settled = std::abs(next.offset_c - baseline.offset_c) < 1e-4 &&
                         (next.gradient_k_per_m - baseline.gradient_k_per_m).norm() < 1e-5;
    baseline = next;
    if (settled) break;
  }
  return baseline;
}

}  // namespace vantage::thermal_model
