// Mission settings: the defaults a phase fills in, and the checks CreateMission runs (gRPC, and REST through it),
// with the REST API's words for the strategy and registration method. No database: the functions alone.

#include <cmath>
#include <optional>
#include <stdexcept>

#include <gtest/gtest.h>

#include "mission/lib/mission_settings.hpp"
#include "vantage/geometry/scanner_defaults.hpp"

namespace vantage::mission {
namespace {

TEST(MissionSettings, ThePhaseSetsTheScannerAndPlanner) {
  v1::MissionSettings settings;
  settings.set_scanner_height_m(1.2);
  const v1::ScannerSettings structural = ScannerSettingsFor(settings, v1::PHASE_STRUCTURAL);
  EXPECT_DOUBLE_EQ(structural.fov_min_deg(), -60.0);
  EXPECT_DOUBLE_EQ(structural.fov_max_deg(), 90.0);
  EXPECT_DOUBLE_EQ(structural.scanner_height_m(), 1.2);
  EXPECT_DOUBLE_EQ(structural.horizontal_step_deg(), 0.25);
  const v1::ScannerSettings mep = ScannerSettingsFor(settings, v1::PHASE_MEP);
  EXPECT_DOUBLE_EQ(mep.fov_min_deg(), 30.0);
  EXPECT_DOUBLE_EQ(mep.fov_max_deg(), 90.0);
  EXPECT_DOUBLE_EQ(PlannerSettingsFor(settings, v1::PHASE_MEP).resolution_m(), 0.1);
  EXPECT_DOUBLE_EQ(PlannerSettingsFor(settings, v1::PHASE_STRUCTURAL).resolution_m(), 0.4);

  settings.mutable_planner()->set_max_scans(12);
  const v1::MissionSettings filled = WithDefaults(settings);
  EXPECT_EQ(filled.planner().max_scans(), 12u) << "a set field is kept";
  EXPECT_EQ(filled.planner().stop_unknown_voxels(), 20u);
}

TEST(MissionSettingsValidate, TheDefaultsValidate) {
  EXPECT_EQ(MissionDefaults{}.Validate(), std::nullopt);
  EXPECT_EQ(Validate(WithDefaults({})), std::nullopt);
  EXPECT_EQ(WithDefaults({}).scanner_height_m(), kDefaultScannerHeightM);
}

TEST(MissionSettingsValidate, NaNInfiniteAndOutOfRangeValuesAreNamedWithTheirRangeAndUnit) {
  v1::MissionSettings nan_height;
  nan_height.set_scanner_height_m(std::nan(""));
  EXPECT_EQ(Validate(WithDefaults(nan_height)),
            "scanner_height_m is nan; it must be a finite number above 0 and at most 10 m");
  v1::MissionSettings infinite_step;
  infinite_step.set_horizontal_step_deg(INFINITY);
  EXPECT_EQ(Validate(WithDefaults(infinite_step)),
            "horizontal_step_deg is inf; it must be a finite number above 0 and at most 10 deg");
  v1::MissionSettings coarse;
  coarse.mutable_planner()->set_resolution_m(5.0);
  EXPECT_EQ(Validate(WithDefaults(coarse)), "planner.resolution_m is 5; it must be a finite number from 0.02 to 2 m");
  v1::MissionSettings unknown;
  unknown.set_registration_method(static_cast<v1::RegistrationMethod>(9));
  EXPECT_EQ(Validate(WithDefaults(unknown)), "unknown registration_method 9 (known: icp, ndt)");
  MissionDefaults defaults;
  defaults.max_range_m = std::nan("");
  EXPECT_EQ(defaults.Validate(), "max_range_m is nan; it must be a finite number above 0 and at most 1000 m");
}

// Steps that would sweep more directions than a scan may have points are refused at the mission, before a robot
// is asked for billions of rays; the finest step that fits is taken.
TEST(MissionSettingsValidate, StepsThatSweepMoreThanAScanMayHoldAreRefused) {
  v1::MissionSettings fine;
  fine.set_horizontal_step_deg(0.001);
  const std::optional<std::string> error = Validate(WithDefaults(fine));
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("horizontal_step_deg 0.001 and vertical_step_deg 0.25 sweep 216360000 directions over the "
                        "structural phase's field of view (-60 to 90 deg), more than the 16777216 points"),
            std::string::npos)
      << *error;
  // 0.06 deg both ways: 6000 azimuths x 2501 elevations = 15.0 M over -60..90 deg.
  v1::MissionSettings finest;
  finest.set_horizontal_step_deg(0.06);
  finest.set_vertical_step_deg(0.06);
  EXPECT_EQ(Validate(WithDefaults(finest)), std::nullopt);
  // The MEP phase sweeps its own field of view: wider there than the structural one, the same steps are too many.
  MissionDefaults wide_mep;
  wide_mep.mep_fov_min_deg = -90.0;
  wide_mep.mep_fov_max_deg = 90.0;
  v1::MissionSettings structural_only;
  structural_only.set_horizontal_step_deg(0.06);
  structural_only.set_vertical_step_deg(0.06);
  structural_only.mutable_planner()->set_fov_min_deg(0.0);
  structural_only.mutable_planner()->set_fov_max_deg(90.0);
  const std::optional<std::string> mep_error = Validate(WithDefaults(structural_only, wide_mep), wide_mep);
  ASSERT_TRUE(mep_error.has_value());
  EXPECT_NE(mep_error->find("over the mep phase's field of view (-90 to 90 deg)"), std::string::npos) << *mep_error;
}

TEST(MissionSettingsRestWords, TheRestApiSpeaksWordsAndProtoJsonEnumNames) {
  const std::string named =
      EnumNamesFromRestWords(R"({"settings": {"planner_strategy": "bimbot", "registration_method": "ndt"}})");
  EXPECT_NE(named.find(R"("planner_strategy":"PLANNER_STRATEGY_BIMBOT")"), std::string::npos) << named;
  EXPECT_NE(named.find(R"("registration_method":"REGISTRATION_METHOD_NDT")"), std::string::npos) << named;
  try {
    EnumNamesFromRestWords(R"({"settings": {"planner_strategy": "greedy"}})");
    FAIL() << "an unknown word is refused";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "unknown planner_strategy 'greedy' (known: vantage, bimbot, random, nbts)");
  }
  EXPECT_EQ(EnumNamesFromRestWords(R"({"robot_id": )"), R"({"robot_id": )") << "not JSON: left for the parser";
  EXPECT_EQ(
      RestWordsFromEnumNames(
          R"({"planner_strategy":"PLANNER_STRATEGY_RANDOM","registration_method":"REGISTRATION_METHOD_UNSPECIFIED"})"),
      R"({"planner_strategy":"random","registration_method":""})");
}

}  // namespace
}  // namespace vantage::mission
