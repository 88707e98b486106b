#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

using Json = nlohmann::ordered_json;

// The keys of a JSON object in the order they were written.
std::vector<std::string> Keys(const Json& object) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.push_back(key);
  return keys;
}

TEST(Report, SummaryJsonKeepsTheAgreedKeysAndAddsRaster) {
  const std::string text = SummaryJson(SmallReport());
  const Json json = Json::parse(text);
  const std::vector<std::string> agreed = {"mission_id",
                                           "world",
                                           "seed",
                                           "state",
                                           "scans",
                                           "cloud_points",
                                           "coverage_distance_m",
                                           "coverage",
                                           "coverage_by_class",
                                           "coverage_by_surface_class",
                                           "raster_coverage",
                                           "surface_area_m2",
                                           "registration_error_max_m",
                                           "registration_error_max_deg",
                                           "registration_errors",
                                           "timings"};
  EXPECT_EQ(Keys(json), agreed);
  EXPECT_EQ(json["scans"], 1);
  EXPECT_EQ(json["coverage"], 0.9);
  EXPECT_EQ(json["registration_error_max_m"], 0.004);
  EXPECT_EQ(json["registration_error_max_deg"], 0.05);
  EXPECT_TRUE(json["timings"].is_object());
  EXPECT_EQ(json["coverage_by_class"]["structural"], 0.941176471);  // nine significant digits, as always
  EXPECT_FALSE(json["coverage_by_class"].contains("mep"));          // the world has none
  EXPECT_EQ(json["coverage_by_surface_class"]["wall"], Json({{"share", 0.941176471}, {"area_m2", 85}}));
  EXPECT_EQ(json["raster_coverage"],
            Json({{"cell_m", 0.1}, {"share", 0.75}, {"truth_cells", 400}, {"covered_cells", 300}}));
  EXPECT_FALSE(Has(text, "coverage_visible"));
}

TEST(Report, VisibleCoverageIsReportedBesideAllSurface) {
  EvalReport report = SmallReport();
  VisibleCoverage visible;
  visible.coverage.overall = {90.0, 95.0};
  visible.coverage.by_group[static_cast<int>(sim::ClassGroup::kStructural)] = {80.0, 82.0};
  visible.coverage.by_class[static_cast<int>(sim::SurfaceClass::kWall)] = {80.0, 82.0};
  visible.viewpoint_count = 70;
  report.visible = visible;
  const Json json = Json::parse(SummaryJson(report));
  EXPECT_EQ(json["coverage_visible"], 0.947368421);
  EXPECT_EQ(json["coverage_visible_by_class"], Json({{"structural", 0.975609756}}));
  const Json& surface = json["visible_surface"];
  EXPECT_EQ(surface["area_m2"], 95);
  EXPECT_EQ(surface["share_of_surface"], 0.95);
  EXPECT_EQ(surface["viewpoints"], 70);
  const std::string table = SummaryTable(report);
  EXPECT_TRUE(Has(table, "overall                 90.00 % of   100.00 m2    94.74 % of    95.00 m2")) << table;
  EXPECT_TRUE(Has(table, "raster coverage (top-down, 0.100 m cells): 75.00 % of 400 cells")) << table;
}

}  // namespace
}  // namespace vantage::eval
