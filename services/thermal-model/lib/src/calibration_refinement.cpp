#include "calibration_refinement.hpp"

#include <cmath>

#include <Eigen/Cholesky>

namespace vantage::thermal_model {
namespace {

using Matrix34 = Eigen::Matrix<double, 3, 4>;

double SquaredError(const Matrix34& m, const std::vector<Correspondence>& correspondences) {
  double sum = 0;
  for (const Correspondence& c : correspondences) {
    const Eigen::Vector3d image = m * c.head_m.homogeneous();
    sum += (image.head<2>() / image.z() - c.pixel_px).squaredNorm();
  }
  return sum;
}

}  // namespace

Matrix34 RefineReprojection(const Matrix34& projection, const std::vector<Correspondence>& correspondences,
                            int iterations, double tolerance_px) {
  Matrix34 m = NormalizeProjection(projection);
  double error = SquaredError(m, correspondences);
  double damping = 1e-3;
  const double count = static_cast<double>(correspondences.size());
  for (int iteration = 0; iteration < iterations; ++iteration) {
    Eigen::Matrix<double, 12, 12> normal = Eigen::Matrix<double, 12, 12>::Zero();
    Eigen::Matrix<double, 12, 1> gradient = Eigen::Matrix<double, 12, 1>::Zero();
    for (const Correspondence& c : correspondences) {
      const Eigen::Vector4d x = c.head_m.homogeneous();
      const Eigen::Vector3d image = m * x;
      const double w = image.z();
      const Eigen::Vector2d pixel = image.head<2>() / w;
      const Eigen::Vector2d residual = pixel - c.pixel_px;
      // Entries of M row-major: row 0 then 1 then 2.
      Eigen::Matrix<double, 2, 12> jacobian = Eigen::Matrix<double, 2, 12>::Zero();
      jacobian.block<1, 4>(0, 0) = x.transpose() / w;
      jacobian.block<1, 4>(1, 4) = x.transpose() / w;
      jacobian.block<1, 4>(0, 8) = -pixel.x() * x.transpose() / w;
      jacobian.block<1, 4>(1, 8) = -pixel.y() * x.transpose() / w;
      normal += jacobian.transpose() * jacobian;
      gradient += jacobian.transpose() * residual;
    }
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::Matrix<double, 12, 12> damped = normal;
      damped.diagonal() += damping * (normal.diagonal().array() + 1e-12).matrix();
      const Eigen::Matrix<double, 12, 1> step = damped.ldlt().solve(-gradient);
      Matrix34 candidate = m;
      for (int i = 0; i < 12; ++i) candidate(i / 4, i % 4) += step(i);
      candidate = NormalizeProjection(candidate);
      const double candidate_error = SquaredError(candidate, correspondences);
      if (std::isfinite(candidate_error) && candidate_error < error) {
        const double rms_change = std::abs(std::sqrt(error / count) - std::sqrt(candidate_error / count));
        m = candidate;
        error = candidate_error;
        damping = std::max(damping / 10, 1e-12);
        improved = true;
        if (rms_change < tolerance_px) return m;
      } else {
        damping *= 10;
      }
    }
    if (!improved) break;
  }
  return m;
}

}  // namespace vantage::thermal_model
