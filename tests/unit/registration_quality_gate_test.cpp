// The registration quality gate on figures measured in real cases.

#include <gtest/gtest.h>

#include "vantage/registration/quality_gate.hpp"

namespace vantage::registration {
namespace {

// The figures of two real cases: a correct view into a new room of the basement (little of the scan overlaps the
// map, but nearly all of that overlap fits) passes; the 90 % outlier scan above (more overlap, most of it off) fails.
TEST(QualityGate, JudgesTheShareOfTheOverlapThatFitsNotOfTheWholeScan) {
  RegistrationQuality new_room;
  new_room.fitness = 0.139;
  new_room.overlap = 0.167;
  new_room.inlier_rmse_m = 0.0009;
  new_room.min_hessian_eigenvalue = 0.0164;
  ApplyGate(QualityGateSettings{}, new_room);
  EXPECT_TRUE(new_room.passed) << new_room.reason;
  RegistrationQuality outliers = new_room;
  outliers.fitness = 0.084;
  outliers.overlap = 0.268;
  ApplyGate(QualityGateSettings{}, outliers);
  EXPECT_FALSE(outliers.passed);
  EXPECT_NE(outliers.reason.find("of the overlapping points"), std::string::npos) << outliers.reason;
}

}  // namespace
}  // namespace vantage::registration
