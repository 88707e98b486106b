#include "eval/report.hpp"

#include <cstdio>
#include <sstream>

namespace vantage::eval {
namespace {

std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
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
std::string GroupShares(const CoverageResult& coverage) {
  std::ostringstream out;
  out << "{";
  const char* separator = "";
  for (int g = 0; g < sim::kClassGroupCount; ++g) {
    if (coverage.by_group[g].total_m2 <= 0.0) continue;  // a group the world does not have
    out << separator << "\n    " << Quoted(std::string(sim::ClassGroupName(static_cast<sim::ClassGroup>(g)))) << ": "
        << Number(coverage.by_group[g].share());
    separator = ",";
  }
  out << "\n  }";
  return out.str();
}

// {"wall": {"share": 0.98, "area_m2": 120.5}, ...} for the classes the world has.
std::string ClassShares(const CoverageResult& coverage) {
  std::ostringstream out;
  out << "{";
  const char* separator = "";
  for (int c = 0; c < sim::kSurfaceClassCount; ++c) {
    const AreaShare& share = coverage.by_class[c];
    if (share.total_m2 <= 0.0) continue;
    out << separator << "\n    " << Quoted(std::string(sim::SurfaceClassName(static_cast<sim::SurfaceClass>(c))))
        << ": {\"share\": " << Number(share.share()) << ", \"area_m2\": " << Number(share.total_m2) << "}";
    separator = ",";
  }
  out << "\n  }";
  return out.str();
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

std::string SimulatedTimeJson(const std::vector<StepRow>& steps) {
  const StepTotals totals = Totals(steps);
  std::ostringstream out;
  out << "{\"scans_taken\": " << steps.size() << ", \"scan_s\": " << Number(totals.scan_s)
      << ", \"drive_s\": " << Number(totals.drive_s) << ", \"drive_m\": " << Number(totals.drive_m)
      << ", \"total_s\": " << Number(totals.scan_s + totals.drive_s) << ",\n    \"steps\": [";
  const char* separator = "";
  for (const StepRow& step : steps) {
    out << separator << "\n      {\"scan\": " << step.sequence << ", \"drive_m\": " << Number(step.drive_m)
        << ", \"drive_s\": " << Number(step.drive_s) << ", \"reached\": " << (step.reached ? "true" : "false")
        << ", \"scan_s\": " << Number(step.scan_s) << "}";
    separator = ",";
  }
  out << "\n    ]}";
  return out.str();
}

}  // namespace

std::string SummaryJson(const EvalReport& report) {
  std::ostringstream out;
  out << "{\n  \"mission_id\": " << Quoted(report.mission_id) << ",\n  \"world\": " << Quoted(report.world)
      << ",\n  \"seed\": " << report.seed << ",\n  \"state\": " << Quoted(report.state)
      << ",\n  \"scans\": " << report.scans.size() << ",\n  \"cloud_points\": " << report.cloud_points
      << ",\n  \"coverage_distance_m\": " << Number(report.coverage_distance_m)
      << ",\n  \"coverage\": " << Number(report.coverage.overall.share())
      << ",\n  \"coverage_by_class\": " << GroupShares(report.coverage)
      << ",\n  \"coverage_by_surface_class\": " << ClassShares(report.coverage);
  if (report.visible) {
    const CoverageResult& visible = report.visible->coverage;
    const double surface_m2 = report.coverage.overall.total_m2;
    out << ",\n  \"coverage_visible\": " << Number(visible.overall.share())
        << ",\n  \"coverage_visible_by_class\": " << GroupShares(visible)
        << ",\n  \"coverage_visible_by_surface_class\": " << ClassShares(visible)
        << ",\n  \"visible_surface\": {\"area_m2\": " << Number(visible.overall.total_m2)
        << ", \"share_of_surface\": " << Number(surface_m2 > 0 ? visible.overall.total_m2 / surface_m2 : 0.0)
        << ", \"viewpoints\": " << report.visible->viewpoint_count
        << ", \"viewpoint_spacing_m\": " << Number(report.visible->viewpoint_spacing_m)
        << ", \"time_s\": " << Number(report.visible->time_s) << "}";
  }
  out << ",\n  \"raster_coverage\": {\"cell_m\": " << Number(report.raster.cell_m)
      << ", \"share\": " << Number(report.raster.share()) << ", \"truth_cells\": " << report.raster.truth_cells
      << ", \"covered_cells\": " << report.raster.covered_cells << "}";
  out << ",\n  \"surface_area_m2\": " << Number(report.coverage.overall.total_m2)
      << ",\n  \"registration_error_max_m\": " << Number(report.errors.max_translation_m)
      << ",\n  \"registration_error_max_deg\": " << Number(report.errors.max_rotation_deg)
      << ",\n  \"registration_errors\": [";
  const char* separator = "";
  for (const ScanError& error : report.errors.per_scan) {
    out << separator << "\n    {\"scan\": " << error.sequence << ", \"translation_m\": " << Number(error.translation_m)
        << ", \"rotation_deg\": " << Number(error.rotation_deg) << "}";
    separator = ",";
  }
  out << "\n  ],\n  \"timings\": {\n    \"registration\": [";
  separator = "";
  double registration_total = 0.0;
  for (const ScanRow& scan : report.scans) {
    if (!scan.registered) continue;
    registration_total += scan.registration_time_s;
    out << separator << "\n      {\"scan\": " << scan.sequence << ", \"time_s\": " << Number(scan.registration_time_s)
        << ", \"points\": " << scan.point_count << ", \"fitness\": " << Number(scan.fitness)
        << ", \"inlier_rmse_m\": " << Number(scan.inlier_rmse_m)
        << ", \"passed\": " << (scan.quality_passed ? "true" : "false") << "}";
    separator = ",";
  }
  out << "\n    ],\n    \"registration_total_s\": " << Number(registration_total) << ",\n    \"planning\": [";
  separator = "";
  double planning_total = 0.0;
  for (const PlanRow& plan : report.plans) {
    planning_total += plan.planning_time_s;
    out << separator << "\n      {\"after_scan\": " << plan.after_scan
        << ", \"time_s\": " << Number(plan.planning_time_s) << ", \"stop\": " << (plan.stop ? "true" : "false")
        << ", \"stop_reason\": " << Quoted(plan.stop_reason) << "}";
    separator = ",";
  }
  out << "\n    ],\n    \"planning_total_s\": " << Number(planning_total) << "\n  }";
  // The robot's time (drivers' simulated durations), as opposed to the computing times above.
  if (!report.steps.empty()) out << ",\n  \"simulated_time\": " << SimulatedTimeJson(report.steps);
  out << "\n}\n";
  return out.str();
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
