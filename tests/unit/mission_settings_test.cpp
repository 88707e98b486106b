#include <gtest/gtest.h>

#include "mission/lib/mission_settings.hpp"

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

}  // namespace
}  // namespace vantage::mission
