#include "vantage/thermal_model/thermal_shot.hpp"

#include <cmath>
#include <numbers>

namespace vantage::thermal_model {

Eigen::Matrix3d HeadFromScanner(double pan_deg, double tilt_deg) {
  constexpr double kRad = std::numbers::pi / 180.0;
  // The head frame is carried into the scanner frame by Rz(pan) · Ry(−tilt) (the tilt lifts the view, a negative
  // rotation about y); its inverse takes scanner points back.
  const Eigen::Matrix3d scanner_from_head = (Eigen::AngleAxisd(pan_deg * kRad, Eigen::Vector3d::UnitZ()) *
                                             Eigen::AngleAxisd(-tilt_deg * kRad, Eigen::Vector3d::UnitY()))
                                                .toRotationMatrix();
  return scanner_from_head.transpose();
}

double VignettingModel::LossK(double u_px, double v_px) const {
  if (coefficients_k.empty()) return 0.0;
  const double du = u_px - centre_u_px, dv = v_px - centre_v_px;
  const double r_squared = (du * du + dv * dv) / (half_diagonal_px * half_diagonal_px);
  double loss = 0.0, power = r_squared;
  for (const double coefficient : coefficients_k) {
    loss += coefficient * power;
    power *= r_squared;
  }
  return loss;
}

}  // namespace vantage::thermal_model
