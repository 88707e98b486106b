// PlaneMapSettings: the defaults validate; a value out of range is named with its range and unit.

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "vantage/thermal_model/plane_map_settings.hpp"

namespace vantage::thermal_model {
namespace {

TEST(ThermalPlanesSettings, TheDefaultsValidate) { EXPECT_EQ(PlaneMapSettings{}.Validate(), std::nullopt); }

TEST(ThermalPlanesSettings, OutOfRangeValuesAreNamedWithTheirRangeAndUnit) {
  PlaneMapSettings fine;
  fine.voxel_size_m = 0.001;
  EXPECT_EQ(fine.Validate(), "voxel_size_m is 0.001; it must be a finite number from 0.01 to 0.5 m");
  PlaneMapSettings nan_angle;
  nan_angle.smoothness_angle_deg = std::nan("");
  EXPECT_EQ(nan_angle.Validate(), "smoothness_angle_deg is nan; it must be a finite number above 0 and at most 45 deg");
  PlaneMapSettings few;
  few.min_region_voxels = 1;
  EXPECT_EQ(few.Validate(), "min_region_voxels is 1; it must be from 3 to 1000000 voxels");
  PlaneMapSettings wide;
  wide.normal_radius_m = 0.5;
  EXPECT_EQ(wide.Validate(), "normal_radius_m must be at most 3 voxel_size_m");
  PlaneMapSettings negative;
  negative.pose_follow_m = -1.0;
  EXPECT_EQ(negative.Validate(), "pose_follow_m is -1; it must be a finite number from 0 to 10 m");
}

}  // namespace
}  // namespace vantage::thermal_model
