#pragma once

#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/target_detection.hpp"

namespace vantage::thermal_model {

// M scaled so its third row's rotation part has unit norm and det of its left 3 × 3 is positive: depths in metres.
Eigen::Matrix<double, 3, 4> NormalizeProjection(const Eigen::Matrix<double, 3, 4>& projection);

// Levenberg–Marquardt on the entries of M against the summed squared reprojection error (the DLT minimises an
// algebraic error, which weighs targets unevenly); M's scale is fixed by renormalising after each step.
Eigen::Matrix<double, 3, 4> RefineReprojection(const Eigen::Matrix<double, 3, 4>& projection,
                                               const std::vector<Correspondence>& correspondences, int iterations,
                                               double tolerance_px);

}  // namespace vantage::thermal_model
