#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "eval/coverage.hpp"
#include "eval/errors.hpp"
#include "eval/raster_coverage.hpp"

namespace vantage::eval {

struct ScanRow {
  std::uint32_t sequence = 0;
  bool registered = false;
  Eigen::Isometry3d estimated_mission = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d true_world = Eigen::Isometry3d::Identity();
  std::uint64_t point_count = 0;
  double registration_time_s = 0.0;
  double fitness = 0.0;
  double inlier_rmse_m = 0.0;
  bool quality_passed = false;
  std::string quality_reason;  // why the gate rejected the scan
};

struct PlanRow {
  std::uint32_t after_scan = 0;
  double planning_time_s = 0.0;
  bool stop = false;
  std::string stop_reason;
};

// What one drive-and-scan step took in simulated time (the robot's time, not the computer's), as the agent reported.
struct StepRow {
  std::uint32_t sequence = 0;
  double drive_m = 0.0;
  double drive_s = 0.0;
  bool reached = true;
  double scan_s = 0.0;
};

// Coverage against the visible surface, and what that surface was computed from.
struct VisibleCoverage {
  CoverageResult coverage;  // totals are the visible area
  std::size_t viewpoint_count = 0;
  double viewpoint_spacing_m = 1.0;
  double time_s = 0.0;
};

struct EvalReport {
  std::string mission_id;
  std::string world;
  std::uint64_t seed = 0;
  std::string state;
  std::uint64_t cloud_points = 0;
  double coverage_distance_m = 0.02;
  CoverageResult coverage;                 // against all surface
  std::optional<VisibleCoverage> visible;  // against the visible surface, when computed
  RasterCoverage raster;
  RegistrationErrors errors;
  std::vector<ScanRow> scans;
  std::vector<PlanRow> plans;
  std::vector<StepRow> steps;  // every scan taken, rescans included; empty when the agent's figures were not given
};

std::string SummaryJson(const EvalReport& report);
// One row per scan; estimated columns are empty for a scan that is not registered.
std::string ScansCsv(const std::vector<ScanRow>& scans);
// A human-readable table of the same figures.
std::string SummaryTable(const EvalReport& report);

}  // namespace vantage::eval
