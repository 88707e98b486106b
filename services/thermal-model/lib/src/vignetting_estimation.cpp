#include "vantage/thermal_model/vignetting_estimation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "vantage/geometry/settings_check.hpp"

namespace vantage::thermal_model {

std::optional<std::string> VignettingSettings::Validate() const {
  SettingsCheck check;
  check.Count("terms", static_cast<std::uint64_t>(std::max(terms, 0)), 1, 6, "coefficients")
      .Above("outlier_k", outlier_k, 0.0, 1000.0, "K")
      .Count("sample_step_px", static_cast<std::uint64_t>(std::max(sample_step_px, 0)), 1, 64, "px");
  return check.error();
}

VignettingModel EstimateVignetting(const ThermalShot& flat_target, const VignettingSettings& settings) {
  if (const auto error = settings.Validate()) throw std::invalid_argument("vignetting settings: " + *error);
  const int width = flat_target.width_px, height = flat_target.height_px;
  if (width <= 0 || height <= 0 || flat_target.kelvin.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("vignetting: the flat target's shot is empty or its pixels do not match its size");
  VignettingModel model;
  model.centre_u_px = width / 2.0;
  model.centre_v_px = height / 2.0;
  model.half_diagonal_px = std::hypot(model.centre_u_px, model.centre_v_px);
  const int unknowns = settings.terms + 1;  // T₀ and the coefficients

  struct Sample {
    double r_squared;
    double kelvin;
  };
  std::vector<Sample> samples;
  for (int v = 0; v < height; v += settings.sample_step_px) {
    for (int u = 0; u < width; u += settings.sample_step_px) {
      const double du = u + 0.5 - model.centre_u_px, dv = v + 0.5 - model.centre_v_px;
      const double kelvin = flat_target.At(u, v);
      if (std::isfinite(kelvin))
        samples.push_back({(du * du + dv * dv) / (model.half_diagonal_px * model.half_diagonal_px), kelvin});
    }
  }
  const auto design = [&](const Sample& s) {
    Eigen::VectorXd row(unknowns);
    row(0) = 1.0;
    double power = s.r_squared;
    for (int i = 1; i < unknowns; ++i, power *= s.r_squared) row(i) = -power;  // T = T₀ − Σ cᵢ r^(2i)
    return row;
  };
  Eigen::VectorXd solution = Eigen::VectorXd::Zero(unknowns);
  std::vector<bool> kept(samples.size(), true);
  // Least squares, then once more without the pixels far off the first fit (whatever else is in the view).
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(unknowns, unknowns);
    Eigen::VectorXd right = Eigen::VectorXd::Zero(unknowns);
    std::size_t used = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!kept[i]) continue;
      const Eigen::VectorXd row = design(samples[i]);
      normal += row * row.transpose();
      right += row * samples[i].kelvin;
      ++used;
    }
    if (used < static_cast<std::size_t>(unknowns) * 4)
      throw std::invalid_argument("vignetting: too few usable pixels on the flat target");
    solution = normal.ldlt().solve(right);
    for (std::size_t i = 0; i < samples.size(); ++i)
      kept[i] = std::abs(design(samples[i]).dot(solution) - samples[i].kelvin) <= settings.outlier_k;
  }
  model.coefficients_k.assign(solution.data() + 1, solution.data() + unknowns);
  return model;
}

void CorrectVignetting(ThermalShot& shot, const VignettingModel& model) {
  if (model.coefficients_k.empty()) return;
  for (int v = 0; v < shot.height_px; ++v) {
    for (int u = 0; u < shot.width_px; ++u) {
      shot.kelvin[static_cast<std::size_t>(v) * static_cast<std::size_t>(shot.width_px) +
                  static_cast<std::size_t>(u)] += static_cast<float>(model.LossK(u + 0.5, v + 0.5));
    }
  }
}

}  // namespace vantage::thermal_model
