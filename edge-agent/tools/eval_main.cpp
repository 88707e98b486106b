// vantage-eval: measures a finished (or running) mission against the simulator's ground truth — coverage of the
// world's surface by the registered cloud (against all surface, against the visible surface, and BIMBot's top-down
// raster figure), registration error per scan, per-step timings — and writes the mission's results: the combined
// cloud and the plane model (planes.json, planes.obj, mission frame). With --cloud it measures a PLY file in the
// world frame instead, without a mission.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <nlohmann/json.hpp>

#include "agent/step_times.hpp"
#include "eval/coverage.hpp"
#include "eval/errors.hpp"
#include "eval/eval_thermal.hpp"
#include "eval/plane_ground_truth.hpp"
#include "eval/plane_indexes.hpp"
#include "eval/raster_coverage.hpp"
#include "eval/replay_report.hpp"
#include "eval/report.hpp"
#include "eval/sampled_surface.hpp"
#include "eval/visibility.hpp"
#include "model_conversion.hpp"
#include "replay/replay_folder.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/auth/grpc_auth.hpp"
#include "vantage/auth/secret.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/fleet.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/planes_files.hpp"
#include "vantage/wire/ply.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace {

using vantage::eval::EvalReport;

// A call's context: its deadline and the evaluator's bearer token (an operator's).
std::unique_ptr<grpc::ClientContext> ContextWithDeadline(double seconds, const std::string& token) {
  auto context = std::make_unique<grpc::ClientContext>();
  vantage::auth::AttachToken(*context, token);
  context->set_deadline(std::chrono::system_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(seconds * 1000)));
  return context;
}

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

int Fail(const std::string& message) {
  std::cerr << "vantage-eval: " << message << "\n";
  return 1;
}

// A pass/fail threshold on one figure of the report: a flag each, negative meaning no check.
struct Threshold {
  std::string flag;
  std::string help;
  std::string figure;  // as a failure names it
  std::string unit;    // appended to both numbers of a failure
  bool is_maximum;     // the figure must stay at or below the threshold; otherwise at or above
  // The figure, or nothing when the report lacks it; `unmeasured` then says why.
  std::function<std::optional<double>(const EvalReport&)> measure;
  std::string unmeasured;
};

std::vector<Threshold> Thresholds() {
  const auto registered = [](const EvalReport& report, double value) {
    return report.errors.per_scan.empty() ? std::nullopt : std::optional(value);
  };
  const std::string no_pose = "no registered scan with a true pose";
  return {
      {"require-coverage", "exit 1 when overall coverage (0..1) is below this", "coverage", "", false,
       [](const EvalReport& report) { return std::optional(report.coverage.overall.share()); }, ""},
      {"require-visible-coverage", "exit 1 when coverage of the visible surface (0..1) is below this",
       "visible-surface coverage", "", false,
       [](const EvalReport& report) {
         return report.visible ? std::optional(report.visible->coverage.overall.share()) : std::nullopt;
       },
       "--require-visible-coverage needs --visible"},
      {"max-error-m", "exit 1 when a scan's registration error exceeds this (m)", "registration error", " m", true,
       [=](const EvalReport& report) { return registered(report, report.errors.max_translation_m); }, no_pose},
      {"max-error-deg", "exit 1 when a scan's rotation error exceeds this (deg)", "rotation error", " deg", true,
       [=](const EvalReport& report) { return registered(report, report.errors.max_rotation_deg); }, no_pose},
  };
}

// The failures of the report against the thresholds set on the command line, one message each.
std::vector<std::string> Failures(const vantage::Flags& flags, const EvalReport& report) {
  std::vector<std::string> failures;
  for (const Threshold& threshold : Thresholds()) {
    const double limit = flags.GetDouble(threshold.flag);
    if (limit < 0) continue;
    const std::optional<double> figure = threshold.measure(report);
    if (!figure) {
      failures.push_back(threshold.unmeasured);
    } else if (threshold.is_maximum ? *figure > limit : *figure < limit) {
      failures.push_back(threshold.figure + " " + std::to_string(*figure) + threshold.unit +
                         (threshold.is_maximum ? " exceeds the limit of " : " is below the required ") +
                         std::to_string(limit) + threshold.unit);
    }
  }
  return failures;
}

// Reads the mission's scans, plans, combined cloud and planes (mission frame) from the fleet service; 0 or Fail's code.
int FetchMission(const vantage::Flags& flags, EvalReport& report, std::vector<vantage::eval::ScanPoses>& poses,
                 vantage::PointCloud& cloud_mission, vantage::v1::PlaneModel& planes) {
  const double timeout_s = flags.GetDouble("timeout-s");
  const std::string token = vantage::auth::SecretFromFileOrEnvironment(flags.Get("token-file"), "VANTAGE_TOKEN");
  auto fleet = vantage::v1::Fleet::NewStub(vantage::MakeChannel(flags.Get("fleet")));

  vantage::v1::GetMissionRequest mission_request;
  mission_request.set_mission_id(report.mission_id);
  vantage::v1::Mission mission;
  if (auto status = fleet->GetMission(ContextWithDeadline(timeout_s, token).get(), mission_request, &mission);
      !status.ok()) {
    return Fail("GetMission failed: " + status.error_message());
  }
  report.state = vantage::v1::MissionState_Name(mission.state());

  vantage::v1::ListScansResponse scans;
  if (auto status = fleet->ListScans(ContextWithDeadline(timeout_s, token).get(), mission_request, &scans);
      !status.ok()) {
    return Fail("ListScans failed: " + status.error_message());
  }
  for (const auto& record : scans.scans()) {
    vantage::eval::ScanRow row;
    row.sequence = record.header().sequence();
    row.registered = record.registered() && record.has_estimated_pose();
    row.estimated_mission = vantage::ToIsometry(record.estimated_pose());
    row.true_world = vantage::ToIsometry(record.header().true_pose());
    row.point_count = record.header().point_count();
    row.registration_time_s = record.quality().time_s();
    row.fitness = record.quality().fitness();
    row.inlier_rmse_m = record.quality().inlier_rmse_m();
    row.quality_passed = record.quality().passed();
    row.quality_reason = record.quality().reason();
    if (row.registered && record.header().has_true_pose()) {
      poses.push_back({row.sequence, row.estimated_mission, row.true_world});
    }
    report.scans.push_back(row);
  }
  std::sort(report.scans.begin(), report.scans.end(),
            [](const auto& a, const auto& b) { return a.sequence < b.sequence; });

  vantage::v1::ListPlansResponse plans;
  if (auto status = fleet->ListPlans(ContextWithDeadline(timeout_s, token).get(), mission_request, &plans);
      !status.ok()) {
    return Fail("ListPlans failed: " + status.error_message());
  }
  for (const auto& plan : plans.plans()) {
    report.plans.push_back({plan.after_scan(), plan.planning_time_s(), plan.stop(), plan.stop_reason()});
  }

  vantage::v1::ExportCloudRequest export_request;
  export_request.set_mission_id(report.mission_id);
  export_request.set_voxel_m(flags.GetDouble("voxel-m"));
  auto export_context = ContextWithDeadline(timeout_s, token);
  auto reader = fleet->ExportCloud(export_context.get(), export_request);
  vantage::v1::PackedCloud chunk;
  try {
    while (reader->Read(&chunk)) vantage::Append(cloud_mission, vantage::UnpackCloud(chunk, 1u << 26));
  } catch (const vantage::CodecError& error) {
    return Fail(std::string("ExportCloud sent a bad chunk: ") + error.what());
  }
  if (auto status = reader->Finish(); !status.ok()) return Fail("ExportCloud failed: " + status.error_message());
  report.cloud_points = cloud_mission.size();

  if (auto status = fleet->GetPlanes(ContextWithDeadline(timeout_s, token).get(), mission_request, &planes);
      !status.ok()) {
    return Fail("GetPlanes failed: " + status.error_message());
  }
  return 0;
}

// The plane model against the world's planar regions as far as the scans saw them (wall-climbing paper IV.B: dc, dv,
// a; and what the paper leaves out: found share, labelled area, boundary error, false planes); planes_score.json.
std::string ScorePlaneModel(const vantage::v1::PlaneModel& model, const vantage::sim::World& world,
                            const std::vector<Eigen::Vector3d>& points_world,
                            const Eigen::Isometry3d& world_from_mission) {
  std::vector<vantage::thermal_model::Plane> planes;
  for (const vantage::v1::Plane& plane : model.planes()) planes.push_back(vantage::thermal_model::FromProto(plane));
  const auto ground_truth = vantage::eval::GroundTruthPlanes(world.mesh, points_world);
  const vantage::eval::PlaneMapScore score =
      vantage::eval::ScorePlanes(ground_truth, vantage::eval::PlanesInWorld(planes, world_from_mission));
  std::printf(
      "planes: %zu estimated; structural ground-truth planes >= 1 m2 seen: %zu, found %zu (%.1f %%); dc median %.3f "
      "max %.3f m, dv median %.3f max %.3f m, a median %.2f max %.2f deg, boundary median %.3f max %.3f m; "
      "labelled area %.1f %% of %.1f m2; false structural %zu, false other %zu\n",
      planes.size(), score.judged, score.found, 100.0 * score.found_share, score.centre_distance_median_m,
      score.centre_distance_max_m, score.vertex_distance_median_m, score.vertex_distance_max_m, score.angle_median_deg,
      score.angle_max_deg, score.boundary_error_median_m, score.boundary_error_max_m, 100.0 * score.labelled_area_share,
      score.visible_structural_area_m2, score.false_structural, score.false_other);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const vantage::eval::PlaneIndexes& plane : score.planes) {
    rows.push_back({{"ground_truth_id", plane.ground_truth_id},
                    {"label", std::string(vantage::thermal_model::LabelName(plane.label))},
                    {"visible_area_m2", plane.visible_area_m2},
                    {"found", plane.found},
                    {"label_correct", plane.label_correct},
                    {"dc_m", plane.centre_distance_m},
                    {"dv_m", plane.vertex_distance_m},
                    {"a_deg", plane.angle_deg},
                    {"boundary_error_m", plane.boundary_error_m}});
  }
  const nlohmann::ordered_json document = {{"estimated_planes", planes.size()},
                                           {"judged", score.judged},
                                           {"found", score.found},
                                           {"found_share", score.found_share},
                                           {"dc_median_m", score.centre_distance_median_m},
                                           {"dc_max_m", score.centre_distance_max_m},
                                           {"dv_median_m", score.vertex_distance_median_m},
                                           {"dv_max_m", score.vertex_distance_max_m},
                                           {"a_median_deg", score.angle_median_deg},
                                           {"a_max_deg", score.angle_max_deg},
                                           {"boundary_error_median_m", score.boundary_error_median_m},
                                           {"boundary_error_max_m", score.boundary_error_max_m},
                                           {"labelled_area_share", score.labelled_area_share},
                                           {"visible_structural_area_m2", score.visible_structural_area_m2},
                                           {"false_structural", score.false_structural},
                                           {"false_other", score.false_other},
                                           {"planes", std::move(rows)}};
  return document.dump(2) + "\n";
}

}  // namespace

// A replayed mission: no simulated world to measure coverage against; scans.csv names the recordings, and with
// --ground-truth each registered pose is compared with it (summary.json's registration_errors).
int ReplayResults(const vantage::Flags& flags, const EvalReport& report, const vantage::PointCloud& cloud) {
  vantage::replay::ReplaySettings settings;
  settings.folder = flags.Get("replay-dir");
  settings.poses_csv = flags.Get("replay-poses");
  std::vector<vantage::eval::ReplayScanRow> rows;
  nlohmann::ordered_json scans = nlohmann::ordered_json::array();
  try {
    const std::vector<vantage::replay::ReplayEntry> entries = vantage::replay::LoadReplayFolder(settings);
    std::vector<std::string> names;
    for (const auto& entry : entries) names.push_back(entry.name);
    // The replay base drives on to the next recording after every scan, a rescan included: the n-th scan of the
    // mission is the n-th recording.
    for (const vantage::eval::ScanRow& scan : report.scans) {
      if (scan.sequence < 1 || scan.sequence > names.size()) {
        return Fail("scan " + std::to_string(scan.sequence) + " of the mission has no recording in " + settings.folder);
      }
      rows.push_back({std::filesystem::path(names[scan.sequence - 1]).stem().string(), scan.registered,
                      scan.estimated_mission, std::nullopt, scan.quality_passed, scan.quality_reason});
    }
    if (!flags.Get("ground-truth").empty()) {
      vantage::eval::TieGroundTruth(rows, vantage::eval::ReadGroundTruth(flags.Get("ground-truth"), names));
    }
  } catch (const std::runtime_error& error) {
    return Fail(error.what());
  }
  std::size_t accepted = 0;
  double max_error_m = 0.0;
  double max_error_deg = 0.0;
  for (const vantage::eval::ReplayScanRow& row : rows) {
    accepted += row.passed ? 1 : 0;
    nlohmann::ordered_json scan = {{"scan", row.scan}, {"accepted", row.passed}, {"reason", row.reason}};
    if (row.registered && row.truth_mission) {
      const double error_m = vantage::TranslationDistance(row.estimated_mission, *row.truth_mission);
      const double error_deg = vantage::RotationAngleDeg(row.estimated_mission, *row.truth_mission);
      scan["error_m"] = error_m;
      scan["error_deg"] = error_deg;
      max_error_m = std::max(max_error_m, error_m);
      max_error_deg = std::max(max_error_deg, error_deg);
    }
    scans.push_back(scan);
    std::printf("scan %-24s %s%s\n", row.scan.c_str(),
                row.passed ? "accepted" : "rejected: ", row.passed ? "" : row.reason.c_str());
  }
  nlohmann::ordered_json summary = {{"mission_id", report.mission_id},
                                    {"state", report.state},
                                    {"replay_dir", settings.folder},
                                    {"scans", rows.size()},
                                    {"accepted", accepted},
                                    {"cloud_points", report.cloud_points},
                                    {"per_scan", scans}};
  if (!flags.Get("ground-truth").empty()) {
    summary["ground_truth"] = flags.Get("ground-truth");
    summary["registration_error_max_m"] = max_error_m;
    summary["registration_error_max_deg"] = max_error_deg;
    std::printf("largest error against the ground truth: %.2f mm, %.4f deg\n", max_error_m * 1000, max_error_deg);
  }
  const std::filesystem::path out_dir = flags.Get("out");
  std::filesystem::create_directories(out_dir);
  WriteFile(out_dir / "summary.json", summary.dump(2) + "\n");
  WriteFile(out_dir / "scans.csv", vantage::eval::ReplayScansCsv(rows));
  vantage::WritePly((out_dir / "combined.ply").string(), cloud, "vantage combined cloud, mission frame");
  std::printf("mission %s  state %s  %zu of %zu scans accepted\nwrote %s\n", report.mission_id.c_str(),
              report.state.c_str(), accepted, rows.size(), (out_dir / "summary.json").string().c_str());
  return accepted == rows.size() ? 0 : 1;
}

int main(int argc, char** argv) {
  std::vector<vantage::FlagSpec> specs{
      {"fleet", "127.0.0.1:50060", "address of the vantage.v1.Fleet service", "VANTAGE_FLEET"},
      {"token-file", "", "file holding an operator's bearer token (else env VANTAGE_TOKEN)", "VANTAGE_TOKEN_FILE"},
      {"mission", "", "mission id", ""},
      {"world", "two_rooms", "simulated world the mission ran in", ""},
      {"seed", "1", "seed of the world", ""},
      {"out", "eval-out", "output directory (summary.json, combined.ply, scans.csv, planes.json, planes.obj)", ""},
      {"voxel-m", "0.01", "voxel size the combined cloud is exported at", ""},
      {"sample-spacing-m", "0.05", "spacing of the ground-truth surface samples", ""},
      {"coverage-distance-m", "0.02", "a surface sample is covered within this distance of a registered point", ""},
      {"visible", "true", "also report coverage against the visible surface (seen from a grid of reachable viewpoints)",
       ""},
      {"viewpoint-spacing-m", "1.0", "spacing of the viewpoint grid of the visible surface", ""},
      {"scanner-height-m", "1.4", "scanner height of the visible surface's viewpoints", ""},
      {"raster-cell-m", "0.1", "cell size of the top-down raster coverage", ""},
      {"cloud", "", "evaluate this PLY (world frame) instead of a mission; --fleet and --mission are not used", ""},
      {"score-planes", "true",
       "score the plane model against the world's planar regions (dc, dv, a, found and labelled shares, false "
       "planes; planes_score.json)",
       ""},
      {"thermal", "true",
       "write the thermal results (thermal.ply, anomalies.json, doors.json, orthoimages/) and score the temperatures "
       "against the simulator (summary.json's \"thermal\")",
       ""},
      {"replay-dir", "", "a replayed mission's folder: results named by its recordings, no world to measure", ""},
      {"replay-poses", "", "the replay's poses CSV, when it ordered the recordings", ""},
      {"ground-truth", "", "replay: the recordings' true poses (a CSV, a pose per line, or a pair's single pose)", ""},
      {"step-times", "", "the agent's step_times.csv: simulated drive and scan durations for the summary", ""},
      {"timeout-s", "120", "deadline of each call to the fleet service", ""}};
  for (const Threshold& threshold : Thresholds()) {
    specs.push_back({threshold.flag, "-1", threshold.help + "; negative: no check", ""});
  }
  const vantage::Flags flags(
      argc, argv, "vantage-eval: coverage and registration error of a mission against the simulated world's truth",
      std::move(specs));
  EvalReport report;
  report.mission_id = flags.Get("mission");
  report.world = flags.Get("world");
  report.seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
  report.coverage_distance_m = flags.GetDouble("coverage-distance-m");
  std::vector<vantage::eval::ScanPoses> poses;
  vantage::PointCloud cloud;  // mission frame, or world frame with --cloud
  vantage::v1::PlaneModel planes;
  if (!flags.Get("cloud").empty()) {
    try {
      cloud = vantage::ReadPly(flags.Get("cloud"));
    } catch (const std::runtime_error& error) {
      return Fail(error.what());
    }
    report.state = "CLOUD_FILE";
    report.cloud_points = cloud.size();
  } else {
    if (report.mission_id.empty()) return Fail("--mission (or --cloud) is required");
    if (const int code = FetchMission(flags, report, poses, cloud, planes); code != 0) return code;
    if (!flags.Get("replay-dir").empty()) return ReplayResults(flags, report, cloud);
  }
  report.errors = vantage::eval::ComputeRegistrationErrors(poses);
  if (!flags.Get("step-times").empty()) {
    try {
      for (const auto& step : vantage::agent::ReadStepTimes(flags.Get("step-times"))) {
        report.steps.push_back({step.sequence, step.drive_m, step.drive_s, step.reached, step.scan_s});
      }
    } catch (const std::runtime_error& error) {
      return Fail(error.what());
    }
  }

  vantage::sim::World world;
  try {
    world = vantage::sim::MakeWorld(report.world, report.seed);
  } catch (const std::exception& error) {
    return Fail(error.what());
  }
  const vantage::eval::SampledSurface surface =
      vantage::eval::SampleSurfaceWithNormals(world.mesh, flags.GetDouble("sample-spacing-m"));
  const auto& samples = surface.samples;
  std::vector<std::uint8_t> visible_samples;  // empty: every sample counts as visible
  std::vector<Eigen::Vector3d> points_world;
  points_world.reserve(cloud.size());
  for (const Eigen::Vector3d& point : cloud.points) points_world.push_back(report.errors.world_from_mission * point);
  const auto covered = vantage::eval::CoveredSamples(samples, points_world, report.coverage_distance_m);
  report.coverage = vantage::eval::TallyCoverage(samples, covered);
  if (flags.GetBool("visible")) {
    vantage::eval::VisibilitySettings settings;
    settings.viewpoint_spacing_m = flags.GetDouble("viewpoint-spacing-m");
    settings.scanner_height_m = flags.GetDouble("scanner-height-m");
    const auto start = std::chrono::steady_clock::now();
    vantage::eval::VisibleSurface seen;
    try {
      seen = vantage::eval::ComputeVisibleSurface(world, surface, settings);
    } catch (const std::invalid_argument& error) {
      return Fail(error.what());
    }
    vantage::eval::VisibleCoverage visible;
    visible.coverage = vantage::eval::TallyCoverage(samples, covered, seen.visible);
    visible_samples = seen.visible;
    visible.viewpoint_count = seen.viewpoints.size();
    visible.viewpoint_spacing_m = settings.viewpoint_spacing_m;
    visible.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.visible = visible;
  }
  report.raster = vantage::eval::ComputeRasterCoverage(samples, points_world, flags.GetDouble("raster-cell-m"));

  const std::filesystem::path out_dir = flags.Get("out");
  std::filesystem::create_directories(out_dir);
  std::string summary = vantage::eval::SummaryJson(report);
  if (flags.Get("cloud").empty() && flags.GetBool("thermal")) {
    nlohmann::json thermal;
    try {
      auto fleet = vantage::v1::Fleet::NewStub(vantage::MakeChannel(flags.Get("fleet")));
      const std::string token = vantage::auth::SecretFromFileOrEnvironment(flags.Get("token-file"), "VANTAGE_TOKEN");
      // The world's planted anomalies are its thermal patches (a mesh world's side file); built-in worlds have none.
      std::vector<vantage::eval::AnomalyPoint> planted;
      for (const vantage::sim::ThermalPatch& patch : world.thermal.patches)
        planted.push_back({patch.centre, patch.delta_k});
      thermal =
          vantage::eval::EvaluateThermal(*fleet, token, report.mission_id, flags.GetDouble("timeout-s"), world, surface,
                                         visible_samples, report.errors.world_from_mission, planted, out_dir);
    } catch (const std::runtime_error& error) {
      return Fail(error.what());
    }
    // Without temperatures summary.json stays byte for byte what it was before the thermal work.
    if (!thermal.is_null()) {
      nlohmann::json with_thermal = nlohmann::json::parse(summary);
      with_thermal["thermal"] = std::move(thermal);
      summary = with_thermal.dump(2) + "\n";
    }
  }
  WriteFile(out_dir / "summary.json", summary);
  WriteFile(out_dir / "scans.csv", vantage::eval::ScansCsv(report.scans));
  if (flags.Get("cloud").empty()) {
    vantage::WritePly((out_dir / "combined.ply").string(), cloud, "vantage combined cloud, mission frame");
    WriteFile(out_dir / "planes.json", vantage::PlanesJson(planes));
    WriteFile(out_dir / "planes.obj", vantage::PlanesObj(planes));
    if (flags.GetBool("score-planes")) {
      WriteFile(out_dir / "planes_score.json",
                ScorePlaneModel(planes, world, points_world, report.errors.world_from_mission));
    }
  }
  std::cout << vantage::eval::SummaryTable(report) << "wrote " << (out_dir / "summary.json").string() << "\n";

  const std::vector<std::string> failures = Failures(flags, report);
  for (const std::string& failure : failures) std::cerr << "vantage-eval: FAILED: " << failure << "\n";
  return failures.empty() ? 0 : 1;
}
