#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/thermal_model/thermal_shot.hpp"
#include "vantage/v1/thermal_model.pb.h"

namespace vantage::thermal_model {

// The calibration to and from the wire's. FromProto refuses (std::invalid_argument) a matrix that is not 12 finite
// numbers, a zero matrix, or an image size that is not positive.
v1::CameraCalibration ToProto(const CameraCalibration& calibration);
CameraCalibration FromProto(const v1::CameraCalibration& calibration);
// Whether the message carries a calibration at all (an unset message, or one without a matrix, does not).
bool HasCalibration(const v1::CameraCalibration& calibration);

// The shots decoded and checked (the wire codec's checks, at most `max_shots`); std::invalid_argument naming the shot
// that failed.
std::vector<ThermalShot> DecodeShots(const google::protobuf::RepeatedPtrField<v1::ThermalShot>& shots,
                                     std::size_t max_shots);

}  // namespace vantage::thermal_model
