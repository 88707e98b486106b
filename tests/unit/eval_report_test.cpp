#include <gtest/gtest.h>

#include "eval/report.hpp"

namespace vantage::eval {
namespace {

EvalReport SmallReport() {
  EvalReport report;
  report.mission_id = "m1";
  report.world = "two_rooms";
  report.coverage.overall = {90.0, 100.0};
  report.coverage.by_group[static_cast<int>(sim::ClassGroup::kStructural)] = {80.0, 85.0};
  report.coverage.by_group[static_cast<int>(sim::ClassGroup::kFurniture)] = {10.0, 15.0};
  report.coverage.by_class[static_cast<int>(sim::SurfaceClass::kWall)] = {80.0, 85.0};
  report.coverage.by_class[static_cast<int>(sim::SurfaceClass::kFurniture)] = {10.0, 15.0};
  report.raster = {0.1, 400, 300};
  report.errors.max_translation_m = 0.004;
  report.errors.max_rotation_deg = 0.05;
  report.scans.push_back({});
  return report;
}

bool Has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Report, SummaryJsonKeepsTheAgreedKeysAndAddsRaster) {
  const std::string json = SummaryJson(SmallReport());
  EXPECT_TRUE(Has(json, "\"scans\": 1,"));
  EXPECT_TRUE(Has(json, "\"coverage\": 0.9,"));
  EXPECT_TRUE(Has(json, "\"registration_error_max_m\": 0.004,"));
  EXPECT_TRUE(Has(json, "\"registration_error_max_deg\": 0.05,"));
  EXPECT_TRUE(Has(json, "\"timings\": {"));
  EXPECT_TRUE(Has(json, "\"structural\": 0.941176471"));
  EXPECT_FALSE(Has(json, "\"mep\""));  // the world has none
  EXPECT_TRUE(Has(json, "\"wall\": {\"share\": 0.941176471, \"area_m2\": 85}"));
  EXPECT_TRUE(Has(json,
                  "\"raster_coverage\": {\"cell_m\": 0.1, \"share\": 0.75, \"truth_cells\": 400, "
                  "\"covered_cells\": 300}"));
  EXPECT_FALSE(Has(json, "coverage_visible"));
}

TEST(Report, VisibleCoverageIsReportedBesideAllSurface) {
  EvalReport report = SmallReport();
  VisibleCoverage visible;
  visible.coverage.overall = {90.0, 95.0};
  visible.coverage.by_group[static_cast<int>(sim::ClassGroup::kStructural)] = {80.0, 82.0};
  visible.coverage.by_class[static_cast<int>(sim::SurfaceClass::kWall)] = {80.0, 82.0};
  visible.viewpoint_count = 70;
  report.visible = visible;
  const std::string json = SummaryJson(report);
  EXPECT_TRUE(Has(json, "\"coverage_visible\": 0.947368421,"));
  EXPECT_TRUE(Has(json, "\"coverage_visible_by_class\": {\n    \"structural\": 0.975609756\n  }"));
  EXPECT_TRUE(Has(json, "\"visible_surface\": {\"area_m2\": 95, \"share_of_surface\": 0.95, \"viewpoints\": 70"));
  const std::string table = SummaryTable(report);
  EXPECT_TRUE(Has(table, "overall                 90.00 % of   100.00 m2    94.74 % of    95.00 m2")) << table;
  EXPECT_TRUE(Has(table, "raster coverage (top-down, 0.100 m cells): 75.00 % of 400 cells")) << table;
}

}  // namespace
}  // namespace vantage::eval
