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

}  // namespace

std::string SummaryJson(const EvalReport& report) {
  std::ostringstream out;
  out << "{\n  \"mission_id\": " << Quoted(report.mission_id) << ",\n  \"world\": " << Quoted(report.world)
      << ",\n  \"seed\": " << report.seed << ",\n  \"state\": " << Quoted(report.state)
      << ",\n  \"scans\": " << report.scans.size() << ",\n  \"cloud_points\": " << report.cloud_points
      << ",\n  \"coverage_distance_m\": " << Number(report.coverage_distance_m)
      << ",\n  \"coverage\": " << Number(report.coverage.overall.share()) << ",\n  \"coverage_by_class\": {";
  const char* separator = "";
  for (int g = 0; g < sim::kClassGroupCount; ++g) {
    if (report.coverage.by_group[g].total_m2 <= 0.0) continue;  // a group the world does not have
    out << separator << "\n    " << Quoted(std::string(sim::ClassGroupName(static_cast<sim::ClassGroup>(g)))) << ": "
        << Number(report.coverage.by_group[g].share());
    separator = ",";
  }
  out << "\n  },\n  \"coverage_by_surface_class\": {";
  separator = "";
  for (int c = 0; c < sim::kSurfaceClassCount; ++c) {
    const AreaShare& share = report.coverage.by_class[c];
    if (share.total_m2 <= 0.0) continue;
    out << separator << "\n    " << Quoted(std::string(sim::SurfaceClassName(static_cast<sim::SurfaceClass>(c))))
        << ": {\"share\": " << Number(share.share()) << ", \"area_m2\": " << Number(share.total_m2) << "}";
    separator = ",";
  }
  out << "\n  },\n  \"surface_area_m2\": " << Number(report.coverage.overall.total_m2)
      << ",\n  \"registration_error_max_m\": " << Number(report.errors.max_translation_m)
      << ",\n  \"registration_error_max_deg\": " << Number(report.errors.max_rotation_deg)
      << ",\n  \"registration_errors\": [";
  separator = "";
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
  out << "\n    ],\n    \"planning_total_s\": " << Number(planning_total) << "\n  }\n}\n";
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
  std::snprintf(line, sizeof line, "coverage (within %.3f m): %.2f %% overall\n", report.coverage_distance_m,
                100.0 * report.coverage.overall.share());
  out << line;
  for (int g = 0; g < sim::kClassGroupCount; ++g) {
    const AreaShare& share = report.coverage.by_group[g];
    if (share.total_m2 <= 0.0) continue;
    std::snprintf(line, sizeof line, "  %-12s %6.2f %%  of %8.2f m2\n",
                  std::string(sim::ClassGroupName(static_cast<sim::ClassGroup>(g))).c_str(), 100.0 * share.share(),
                  share.total_m2);
    out << line;
  }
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
  return out.str();
}

}  // namespace vantage::eval
