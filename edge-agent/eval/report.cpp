#include "eval/report.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <nlohmann/json.hpp>

namespace vantage::eval {
namespace {

using Json = nlohmann::ordered_json;  // keeps the keys in the order below, which readers of summary.json expect

// Nine significant digits, as summary.json has always had: a run's figures diff cleanly against an earlier run's.
double Rounded(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return std::strtod(text, nullptr);
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

void PoseColumns(std::ostringstream& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const Eigen::Vector3d t = pose.translation();
  out << Number(t.x()) << ',' << Number(t.y()) << ',' << Number(t.z()) << ',' << Number(q.w()) << ',' << Number(q.x())
      << ',' << Number(q.y()) << ',' << Number(q.z());
}

// {"structural": 0.97, ...} for the groups the world has.
Json GroupShares(const CoverageResult& coverage) {
  Json shares = Json::object();
  for (int g = 0; g < sim::kClassGroupCount; ++g) {
    if (coverage.by_group[g].total_m2 <= 0.0) continue;  // a group the world does not have
    shares[std::string(sim::ClassGroupName(static_cast<sim::ClassGroup>(g)))] = Rounded(coverage.by_group[g].share());
  }
  return shares;
}

// {"wall": {"share": 0.98, "area_m2": 120.5}, ...} for the classes the world has.
Json ClassShares(const CoverageResult& coverage) {
  Json shares = Json::object();
  for (int c = 0; c < sim::kSurfaceClassCount; ++c) {
    const AreaShare& share = coverage.by_class[c];
    if (share.total_m2 <= 0.0) continue;
    shares[std::string(sim::SurfaceClassName(static_cast<sim::SurfaceClass>(c)))] = {
        {"share", Rounded(share.share())}, {"area_m2", Rounded(share.total_m2)}};
  }
  return shares;
}

struct StepTotals {
  double drive_m = 0.0, drive_s = 0.0, scan_s = 0.0;
};

StepTotals Totals(const std::vector<StepRow>& steps) {
  StepTotals totals;
  for (const StepRow& step : steps) {
    totals.drive_m += step.drive_m;
    totals.drive_s += step.drive_s;
    totals.scan_s += step.scan_s;
  }
  return totals;
}

Json SimulatedTimeJson(const std::vector<StepRow>& steps) {
  const StepTotals totals = Totals(steps);
  Json rows = Json::array();
  for (const StepRow& step : steps) {
    rows.push_back({{"scan", step.sequence},
                    {"drive_m", Rounded(step.drive_m)},
                    {"drive_s", Rounded(step.drive_s)},
                    {"reached", step.reached},
                    {"scan_s", Rounded(step.scan_s)}});
  }
  return {{"scans_taken", steps.size()},
          {"scan_s", Rounded(totals.scan_s)},
          {"drive_s", Rounded(totals.drive_s)},
          {"drive_m", Rounded(totals.drive_m)},
          {"total_s", Rounded(totals.scan_s + totals.drive_s)},
          {"steps", rows}};
}

Json VisibleSurfaceJson(const VisibleCoverage& visible, double surface_m2) {
  const double area_m2 = visible.coverage.overall.total_m2;
  return {{"area_m2", Rounded(area_m2)},
          {"share_of_surface", Rounded(surface_m2 > 0 ? area_m2 / surface_m2 : 0.0)},
          {"viewpoints", visible.viewpoint_count},
          {"viewpoint_spacing_m", Rounded(visible.viewpoint_spacing_m)},
          {"time_s", Rounded(visible.time_s)}};
}

Json TimingsJson(const EvalReport& report) {
  Json registration = Json::array();
  double registration_total = 0.0;
  for (const ScanRow& scan : report.scans) {
    if (!scan.registered) continue;
    registration_total += scan.registration_time_s;
    registration.push_back({{"scan", scan.sequence},
                            {"time_s", Rounded(scan.registration_time_s)},
                            {"points", scan.point_count},
                            {"fitness", Rounded(scan.fitness)},
                            {"inlier_rmse_m", Rounded(scan.inlier_rmse_m)},
                            {"passed", scan.quality_passed}});
  }
  Json planning = Json::array();
  double planning_total = 0.0;
  for (const PlanRow& plan : report.plans) {
    planning_total += plan.planning_time_s;
    planning.push_back({{"after_scan", plan.after_scan},
                        {"time_s", Rounded(plan.planning_time_s)},
                        {"stop", plan.stop},
                        {"stop_reason", plan.stop_reason}});
  }
  return {{"registration", registration},
          {"registration_total_s", Rounded(registration_total)},
          {"planning", planning},
          {"planning_total_s", Rounded(planning_total)}};
}

}  // namespace

std::string SummaryJson(const EvalReport& report) {
  Json summary = {{"mission_id", report.mission_id},
                  {"world", report.world},
                  {"seed", report.seed},
                  {"state", report.state},
                  {"scans", report.scans.size()},
                  {"cloud_points", report.cloud_points},
                  {"coverage_distance_m", Rounded(report.coverage_distance_m)},
                  {"coverage", Rounded(report.coverage.overall.share())},
                  {"coverage_by_class", GroupShares(report.coverage)},
                  {"coverage_by_surface_class", ClassShares(report.coverage)}};
  if (report.visible) {
    const CoverageResult& visible = report.visible->coverage;
    summary["coverage_visible"] = Rounded(visible.overall.share());
    summary["coverage_visible_by_class"] = GroupShares(visible);
    summary["coverage_visible_by_surface_class"] = ClassShares(visible);
    summary["visible_surface"] = VisibleSurfaceJson(*report.visible, report.coverage.overall.total_m2);
  }
  summary["raster_coverage"] = {{"cell_m", Rounded(report.raster.cell_m)},
                                {"share", Rounded(report.raster.share())},
                                {"truth_cells", report.raster.truth_cells},
                                {"covered_cells", report.raster.covered_cells}};
  summary["surface_area_m2"] = Rounded(report.coverage.overall.total_m2);
  summary["registration_error_max_m"] = Rounded(report.errors.max_translation_m);
  summary["registration_error_max_deg"] = Rounded(report.errors.max_rotation_deg);
  Json errors = Json::array();
  for (const ScanError& error : report.errors.per_scan) {
    errors.push_back({{"scan", error.sequence},
                      {"translation_m", Rounded(error.translation_m)},
                      {"rotation_deg", Rounded(error.rotation_deg)}});
  }
  summary["registration_errors"] = errors;
  summary["timings"] = TimingsJson(report);
  // The robot's time (drivers' simulated durations), as opposed to the computing times above.
  if (!report.steps.empty()) summary["simulated_time"] = SimulatedTimeJson(report.steps);
  return summary.dump(2) + "\n";
}

std::string ScansCsv(const std::vector<ScanRow>& scans) {
  std::ostringstream out;
  out << "scan,est_x,est_y,est_z,est_qw,est_qx,est_qy,est_qz,true_x,true_y,true_z,true_qw,true_qx,true_qy,true_qz\n";
  for (const ScanRow& scan : scans) {
    out << scan.sequence << ',';
    if (scan.registered) {
      PoseColumns(out, scan.estimated_mission);
    } else {
      out << ",,,,,,";
    }
    out << ',';
    PoseColumns(out, scan.true_world);
    out << '\n';
  }
  return out.str();
}

std::string SummaryTable(const EvalReport& report) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "mission %s  world %s seed %llu  state %s  scans %zu  cloud %llu points\n",
                report.mission_id.c_str(), report.world.c_str(), static_cast<unsigned long long>(report.seed),
                report.state.c_str(), report.scans.size(), static_cast<unsigned long long>(report.cloud_points));
  out << line;
  // Coverage: against all surface, and against the visible surface when it was computed.
  const CoverageResult* visible = report.visible ? &report.visible->coverage : nullptr;
  std::snprintf(line, sizeof line, "coverage within %.3f m      all surface            visible surface\n",
                report.coverage_distance_m);
  out << line;
  const auto row = [&](const std::string& name, const AreaShare& all, const AreaShare* seen) {
    if (all.total_m2 <= 0.0) return;
    int length = std::snprintf(line, sizeof line, "  %-22s %6.2f %% of %8.2f m2", name.c_str(), 100.0 * all.share(),
                               all.total_m2);
    if (seen && length > 0) {
      std::snprintf(line + length, sizeof line - length, "   %6.2f %% of %8.2f m2", 100.0 * seen->share(),
                    seen->total_m2);
    }
    out << line << "\n";
  };
  row("overall", report.coverage.overall, visible ? &visible->overall : nullptr);
  for (int g = 0; g < sim::kClassGroupCount; ++g) {
    row(std::string(sim::ClassGroupName(static_cast<sim::ClassGroup>(g))), report.coverage.by_group[g],
        visible ? &visible->by_group[g] : nullptr);
  }
  for (int c = 0; c < sim::kSurfaceClassCount; ++c) {
    row("  " + std::string(sim::SurfaceClassName(static_cast<sim::SurfaceClass>(c))), report.coverage.by_class[c],
        visible ? &visible->by_class[c] : nullptr);
  }
  if (report.visible) {
    std::snprintf(line, sizeof line, "visible surface: %.1f %% of all, from %zu viewpoints %.2f m apart (%.2f s)\n",
                  report.coverage.overall.total_m2 > 0
                      ? 100.0 * visible->overall.total_m2 / report.coverage.overall.total_m2
                      : 0.0,
                  report.visible->viewpoint_count, report.visible->viewpoint_spacing_m, report.visible->time_s);
    out << line;
  }
  std::snprintf(line, sizeof line, "raster coverage (top-down, %.3f m cells): %.2f %% of %zu cells\n",
                report.raster.cell_m, 100.0 * report.raster.share(), report.raster.truth_cells);
  out << line;
  out << " scan  error_m    error_deg  reg_time_s  fitness\n";
  for (const ScanRow& scan : report.scans) {
    double error_m = -1, error_deg = -1;
    for (const ScanError& error : report.errors.per_scan) {
      if (error.sequence == scan.sequence) {
        error_m = error.translation_m;
        error_deg = error.rotation_deg;
      }
    }
    std::snprintf(line, sizeof line, " %4u  %9.5f  %9.4f  %10.3f  %7.4f%s\n", scan.sequence, error_m, error_deg,
                  scan.registration_time_s, scan.fitness, scan.registered ? "" : "  (not registered)");
    out << line;
  }
  std::snprintf(line, sizeof line, "max registration error: %.5f m, %.4f deg\n", report.errors.max_translation_m,
                report.errors.max_rotation_deg);
  out << line;
  if (!report.steps.empty()) {
    const StepTotals totals = Totals(report.steps);
    std::snprintf(line, sizeof line,
                  "simulated robot time: %zu scans %.1f s, driving %.2f m %.1f s; total %.1f s (%.1f min)\n",
                  report.steps.size(), totals.scan_s, totals.drive_m, totals.drive_s, totals.scan_s + totals.drive_s,
                  (totals.scan_s + totals.drive_s) / 60.0);
    out << line;
  }
  return out.str();
}

}  // namespace vantage::eval
