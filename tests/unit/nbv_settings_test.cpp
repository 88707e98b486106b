// NbvSettings and PhasedSettings: the defaults, and Validate's refusals (field, value, range and unit).

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "vantage/geometry/scanner_defaults.hpp"
#include "vantage/nbv/nbv_settings.hpp"
#include "vantage/nbv/phases.hpp"

namespace vantage::nbv {
namespace {

TEST(NbvSettings, TheDefaultsValidate) {
  const NbvSettings settings;
  EXPECT_EQ(settings.Validate(), std::nullopt);
  EXPECT_EQ(settings.scanner_height_m, kDefaultScannerHeightM);
  EXPECT_EQ(PhasedSettings{}.Validate(), std::nullopt);
}

TEST(NbvSettings, NaNInfiniteAndOutOfRangeValuesAreNamedWithTheirRangeAndUnit) {
  NbvSettings nan_decay;
  nan_decay.lambda_per_m = std::nan("");
  EXPECT_EQ(nan_decay.Validate(), "lambda_per_m is nan; it must be a finite number from 0 to 10 per m");
  NbvSettings infinite_range;
  infinite_range.max_range_m = INFINITY;
  EXPECT_EQ(infinite_range.Validate(), "max_range_m is inf; it must be a finite number above 0 and at most 1000 m");
  NbvSettings fine;
  fine.resolution_m = 0.01;
  EXPECT_EQ(fine.Validate(), "resolution_m is 0.01; it must be a finite number from 0.02 to 2 m");
  NbvSettings upside_down;
  upside_down.fov_min_deg = 60.0;
  upside_down.fov_max_deg = 30.0;
  EXPECT_EQ(upside_down.Validate(), "the field of view must satisfy -90 <= fov_min_deg < fov_max_deg <= 90 deg");
  NbvSettings many_scans;
  many_scans.max_scans = 20'000;
  EXPECT_EQ(many_scans.Validate(), "max_scans is 20000; it must be from 0 to 10000 scans (0: no cap)");
}

TEST(PhasedSettings, EachPhaseIsValidatedAsThePlannerSeesIt) {
  PhasedSettings settings;
  settings.mep.resolution_m = std::nan("");
  EXPECT_EQ(settings.Validate(), "mep.resolution_m is nan; it must be a finite number from 0.02 to 2 m");
  settings = {};
  settings.common.scanner_height_m = -1.0;
  EXPECT_EQ(settings.Validate(),
            "structural.scanner_height_m is -1; it must be a finite number above 0 and at most 10 m");
}

// The phases as BIMBot 4.2 sets them, field by field (they were nine positional numbers).
TEST(PhasedSettings, ThePhasesDefaults) {
  const NbvSettings structural = SettingsFor(PhasedSettings{}, Phase::kStructural);
  EXPECT_EQ(structural.resolution_m, 0.4);
  EXPECT_EQ(structural.fov_min_deg, -60.0);
  EXPECT_EQ(structural.fov_max_deg, 90.0);
  EXPECT_EQ(structural.candidate_spacing_m, 0.4);
  EXPECT_EQ(structural.stop_unknown_voxels, 20u);
  EXPECT_EQ(structural.stop_surface_fraction, 0.015);
  EXPECT_EQ(structural.explore_unknown_m2, 8.0);
  EXPECT_EQ(structural.ray_spacing_range_m, 8.0);
  EXPECT_EQ(structural.stop_window_m, 10.0);
  const NbvSettings mep = SettingsFor(PhasedSettings{}, Phase::kMep);
  EXPECT_EQ(mep.resolution_m, 0.1);
  EXPECT_EQ(mep.fov_min_deg, 30.0);
  EXPECT_EQ(mep.fov_max_deg, 90.0);
  EXPECT_EQ(mep.candidate_spacing_m, 0.8);
  EXPECT_EQ(mep.stop_unknown_voxels, 20u);
  EXPECT_EQ(mep.stop_surface_fraction, 0.002);
  EXPECT_EQ(mep.explore_unknown_m2, 0.0);
  EXPECT_EQ(mep.ray_spacing_range_m, 4.0);
  EXPECT_EQ(mep.stop_window_m, 0.0);
}

}  // namespace
}  // namespace vantage::nbv
