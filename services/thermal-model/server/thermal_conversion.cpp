#include "thermal_conversion.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage::thermal_model {

v1::CameraCalibration ToProto(const CameraCalibration& calibration) {
  v1::CameraCalibration out;
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 4; ++column) out.add_projection(calibration.projection(row, column));
  }
  out.set_reprojection_rms_px(calibration.reprojection_rms_px);
  out.set_reprojection_max_px(calibration.reprojection_max_px);
  out.set_correspondences(calibration.correspondences);
  out.set_width_px(static_cast<std::uint32_t>(std::max(0, calibration.width_px)));
  out.set_height_px(static_cast<std::uint32_t>(std::max(0, calibration.height_px)));
  v1::Vignetting* vignetting = out.mutable_vignetting();
  vignetting->set_centre_u_px(calibration.vignetting.centre_u_px);
  vignetting->set_centre_v_px(calibration.vignetting.centre_v_px);
  vignetting->set_half_diagonal_px(calibration.vignetting.half_diagonal_px);
  for (const double coefficient : calibration.vignetting.coefficients_k) vignetting->add_coefficients_k(coefficient);
  return out;
}

bool HasCalibration(const v1::CameraCalibration& calibration) { return calibration.projection_size() > 0; }

CameraCalibration FromProto(const v1::CameraCalibration& calibration) {
  if (calibration.projection_size() != 12) {
    throw std::invalid_argument(
        fmt::format("the calibration's matrix has {} numbers, not 12", calibration.projection_size()));
  }
  CameraCalibration out;
  for (int index = 0; index < 12; ++index) {
    const double value = calibration.projection(index);
    if (!std::isfinite(value)) throw std::invalid_argument("the calibration's matrix is not finite");
    out.projection(index / 4, index % 4) = value;
  }
  if (out.projection.isZero()) throw std::invalid_argument("the calibration's matrix is zero");
  constexpr std::uint32_t kMaxSide = 16384;
  if (calibration.width_px() == 0 || calibration.height_px() == 0 || calibration.width_px() > kMaxSide ||
      calibration.height_px() > kMaxSide) {
    throw std::invalid_argument(fmt::format("the calibration's image size {} x {} px is not in 1..{}",
                                            calibration.width_px(), calibration.height_px(), kMaxSide));
  }
  out.width_px = static_cast<int>(calibration.width_px());
  out.height_px = static_cast<int>(calibration.height_px());
  out.reprojection_rms_px = calibration.reprojection_rms_px();
  out.reprojection_max_px = calibration.reprojection_max_px();
  out.correspondences = calibration.correspondences();
  const v1::Vignetting& vignetting = calibration.vignetting();
  out.vignetting.centre_u_px = vignetting.centre_u_px();
  out.vignetting.centre_v_px = vignetting.centre_v_px();
  out.vignetting.half_diagonal_px = vignetting.half_diagonal_px() > 0 ? vignetting.half_diagonal_px() : 1.0;
  constexpr int kMaxCoefficients = 8;
  if (vignetting.coefficients_k_size() > kMaxCoefficients) {
    throw std::invalid_argument(fmt::format("the vignetting model has more than {} coefficients", kMaxCoefficients));
  }
  for (const double coefficient : vignetting.coefficients_k()) {
    if (!std::isfinite(coefficient)) throw std::invalid_argument("the vignetting model is not finite");
    out.vignetting.coefficients_k.push_back(coefficient);
  }
  return out;
}

std::vector<ThermalShot> DecodeShots(const google::protobuf::RepeatedPtrField<v1::ThermalShot>& shots,
                                     std::size_t max_shots) {
  if (static_cast<std::size_t>(shots.size()) > max_shots) {
    throw std::invalid_argument(fmt::format("{} thermal shots, more than {}", shots.size(), max_shots));
  }
  std::vector<ThermalShot> decoded;
  decoded.reserve(static_cast<std::size_t>(shots.size()));
  for (int index = 0; index < shots.size(); ++index) {
    try {
      decoded.push_back(DecodeThermalShot(shots.Get(index)));
    } catch (const std::exception& error) {
      throw std::invalid_argument(fmt::format("thermal shot {}: {}", index, error.what()));
    }
  }
  return decoded;
}

}  // namespace vantage::thermal_model
