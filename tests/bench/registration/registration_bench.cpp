// vantage-registration benchmark: simulated TLS scans with 40 cm / 5° odometry error registered against the combined
// map by Vantage's ICP (point-to-plane, point-to-point) and by PCL's ICP, GICP and NDT with the same stages, in one
// run; then Vantage point-to-plane (and PCL ICP where affordable) against scan size. Prints tables; asserts nothing.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include <tbb/info.h>

#include "drivers/scan_presets.hpp"
#include "pcl_baselines.hpp"
#include "replay/pose_prior.hpp"
#include "support/registration_sim_sequence.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/registration/memory.hpp"
#include "vantage/registration/refine_poses.hpp"
#include "vantage/registration/register_scan.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/wire/ply.hpp"

namespace vantage::bench {
namespace {

using registration::CombinedMap;
using registration::RegistrationResult;
using registration::RegistrationSettings;
using registration::testing::SimScan;

struct Row {
  std::string method;
  std::string note;
  std::size_t scans = 0;
  double seconds = 0.0;      // summed: registration as a whole (Vantage: preprocess + crop + ICP + gate)
  double icp_seconds = 0.0;  // summed: the alignment alone
  double iterations = 0.0;
  double max_error_mm = 0.0;
  double max_error_deg = 0.0;
  double sum_error_mm = 0.0;
};

void Add(Row& row, double seconds, double icp_seconds, int iterations, const Eigen::Isometry3d& pose,
         const Eigen::Isometry3d& truth) {
  ++row.scans;
  row.seconds += seconds;
  row.icp_seconds += icp_seconds;
  row.iterations += iterations;
  const double mm = TranslationDistance(pose, truth) * 1000;
  row.max_error_mm = std::max(row.max_error_mm, mm);
  row.max_error_deg = std::max(row.max_error_deg, RotationAngleDeg(pose, truth));
  row.sum_error_mm += mm;
}

// Ratios compare alignment times on the same scans: PCL ICP's per-scan time over this method's.
void PrintRows(const std::vector<Row>& rows) {
  double baseline_s = 0.0;
  for (const Row& row : rows) {
    if (row.method == "PCL ICP" && row.scans > 0) baseline_s = row.icp_seconds / static_cast<double>(row.scans);
  }
  std::printf(
      "| method | scans | s/scan (all) | s/scan (align) | iterations/scan | mean err mm | max err mm | "
      "max err deg | PCL ICP ÷ this (align) | note |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    if (row.scans == 0) continue;
    const double n = static_cast<double>(row.scans);
    const double align_s = row.icp_seconds / n;
    char ratio[32] = "—";
    if (baseline_s > 0.0) std::snprintf(ratio, sizeof ratio, "%.1f×", baseline_s / align_s);
    std::printf("| %s | %zu | %.3f | %.3f | %.0f | %.3f | %.3f | %.4f | %s | %s |\n", row.method.c_str(), row.scans,
                row.seconds / n, align_s, row.iterations / n, row.sum_error_mm / n, row.max_error_mm, row.max_error_deg,
                ratio, row.note.c_str());
  }
  std::fflush(stdout);
}

// The same inputs PCL gets for every method: the preprocessed scan sampled at each stage's voxel, the map crop.
std::vector<BaselineStage> StagesFor(const PointCloud& preprocessed, const registration::IcpSettings& icp) {
  std::vector<BaselineStage> stages;
  for (const registration::IcpStage& stage : registration::StagesOf(icp)) {
    const PointCloud sampled =
        stage.source_voxel_m > 0 ? VoxelDownsample(preprocessed, stage.source_voxel_m) : preprocessed;
    stages.push_back({stage.radius_m, stage.max_iterations, sampled.points});
  }
  return stages;
}

// NDT works on its own scale: voxel resolutions, coarse to fine, on the 5 cm source.
std::vector<BaselineStage> NdtStages(const PointCloud& preprocessed) {
  const PointCloud sampled = VoxelDownsample(preprocessed, 0.05);
  return {{2.0, 35, sampled.points}, {1.0, 35, sampled.points}, {0.5, 35, sampled.points}};
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU time of the whole process: on a shared machine wall time includes waiting for the other engineers' processes,
// CPU time does not (it still pays for the caches they thrash).
double ProcessCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Angular step for a scan of about `points` rays over 360° × (−60…90°).
double StepForPoints(double points) { return std::sqrt(360.0 * 150.0 / points); }

void RunMethods(const Flags& flags, const sim::RayCaster& caster, const std::vector<SimScan>& mission);
void RunScaling(const Flags& flags, const sim::RayCaster& caster,
                const registration::testing::SimSequenceSettings& sequence, const std::vector<SimScan>& mission);
void RunPoseGraph(const Flags& flags, const sim::World& world, const sim::RayCaster& caster);
void RunKitti(const std::string& dir);

int Run(const Flags& flags) {
  const std::string world_name = flags.Get("world");
  const std::size_t scans = static_cast<std::size_t>(std::max(1L, flags.GetInt("scans")));
  const sim::World world = sim::MakeWorld(world_name, 1);
  const sim::RayCaster caster(world.mesh);

  registration::testing::SimSequenceSettings sequence;
  sequence.world = world_name;
  sequence.scans = scans + 1;  // the first builds the map
  const double step_deg = drivers::PresetStepDeg(drivers::ResolutionPreset::kOneSixteenth);
  sequence.scan.horizontal_step_deg = step_deg;
  sequence.scan.vertical_step_deg = step_deg;
  auto start = std::chrono::steady_clock::now();
  const std::vector<SimScan> mission = registration::testing::MakeSimSequence(world, caster, sequence);
  std::printf(
      "# Registration benchmark: world %s, %zu scans at the 1/16 preset (%.4f°, %zu points each), odometry "
      "error %.0f cm / %.0f°, %d TBB threads; scans simulated in %.1f s\n\n",
      world_name.c_str(), mission.size() - 1, step_deg, mission.front().points.size(), sequence.odometry_error_m * 100,
      sequence.odometry_error_deg, tbb::info::default_concurrency(), Seconds(start));

  if (flags.GetInt("methods") != 0) RunMethods(flags, caster, mission);
  if (flags.GetInt("scaling") != 0) RunScaling(flags, caster, sequence, mission);
  if (flags.GetInt("graph-scans") > 1) RunPoseGraph(flags, world, caster);
  if (!flags.Get("kitti-dir").empty()) RunKitti(flags.Get("kitti-dir"));
  return 0;
}

// Each scan registers against the map of all earlier scans at their true poses, so every method meets the same map.
void RunMethods(const Flags& flags, const sim::RayCaster&, const std::vector<SimScan>& mission) {
  const std::size_t scans = mission.size() - 1;
  const std::size_t pcl_icp_scans = static_cast<std::size_t>(flags.GetInt("pcl-icp-scans"));
  const std::size_t pcl_gicp_scans = static_cast<std::size_t>(flags.GetInt("pcl-gicp-scans"));
  auto start = std::chrono::steady_clock::now();
  const RegistrationSettings p2plane;
  RegistrationSettings p2point;
  p2point.icp.metric = registration::IcpMetric::kPointToPoint;
  RegistrationSettings ndt_icp;
  ndt_icp.method = registration::RegistrationMethod::kNdt;
  std::vector<Row> rows = {{"Vantage point-to-plane", "preprocess from raw included in 'all'"},
                           {"Vantage point-to-point", "same stages"},
                           {"Vantage NDT + fine ICP", "PCL NDT 1, 0.5 m on 10 cm, then radii 0.05-0.01 m"},
                           {"PCL ICP", "same stages and inputs"},
                           {"PCL GICP", "same stages and inputs"},
                           {"PCL NDT", "resolutions 2, 1, 0.5 m on the 5 cm source"}};
  CombinedMap map;
  map.Put("0", registration::Preprocess(mission[0].points, p2plane.preprocess), mission[0].truth);
  for (std::size_t i = 1; i < mission.size(); ++i) {
    const SimScan& scan = mission[i];
    const double height_m = scan.truth.translation().z();
    const RegistrationResult plane = RegisterScan({scan.points, false, scan.prior, height_m}, map, {}, p2plane);
    Add(rows[0], plane.quality.time_s, plane.timings.icp_s, plane.quality.iterations, plane.pose, scan.truth);
    const RegistrationResult point = RegisterScan({scan.points, false, scan.prior, height_m}, map, {}, p2point);
    Add(rows[1], point.quality.time_s, point.timings.icp_s, point.quality.iterations, point.pose, scan.truth);
    const RegistrationResult ndt_result = RegisterScan({scan.points, false, scan.prior, height_m}, map, {}, ndt_icp);
    Add(rows[2], ndt_result.quality.time_s, ndt_result.timings.icp_s, ndt_result.quality.iterations, ndt_result.pose,
        scan.truth);
    std::fprintf(stderr, "scan %zu: vantage p2plane %.2f s %.3f mm, p2point %.2f s %.3f mm\n", i, plane.quality.time_s,
                 TranslationDistance(plane.pose, scan.truth) * 1000, point.quality.time_s,
                 TranslationDistance(point.pose, scan.truth) * 1000);

    // PCL sees what Vantage's ICP saw: the preprocessed scan and the map crop around the prior.
    start = std::chrono::steady_clock::now();
    const registration::MapCrop crop = map.Crop(scan.prior.translation(), p2plane.crop_radius_m);
    const double setup_s = plane.timings.preprocess_s + Seconds(start);
    const std::vector<BaselineStage> stages = StagesFor(plane.preprocessed, p2plane.icp);
    if (i <= pcl_icp_scans) {
      const BaselineResult r = PclIcp(crop.points, stages, scan.prior);
      Add(rows[3], setup_s + r.seconds, r.seconds, r.iterations, r.pose, scan.truth);
      std::fprintf(stderr, "scan %zu: pcl icp %.1f s %.3f mm\n", i, r.seconds,
                   TranslationDistance(r.pose, scan.truth) * 1000);
    }
    if (i <= pcl_gicp_scans) {
      const BaselineResult r = PclGicp(crop.points, stages, scan.prior);
      Add(rows[4], setup_s + r.seconds, r.seconds, r.iterations, r.pose, scan.truth);
      std::fprintf(stderr, "scan %zu: pcl gicp %.1f s %.3f mm\n", i, r.seconds,
                   TranslationDistance(r.pose, scan.truth) * 1000);
    }
    const BaselineResult ndt = PclNdt(crop.points, NdtStages(plane.preprocessed), scan.prior);
    Add(rows[5], setup_s + ndt.seconds, ndt.seconds, ndt.iterations, ndt.pose, scan.truth);
    map.Put(std::to_string(i), plane.preprocessed, scan.truth);
  }
  if (pcl_icp_scans < scans) rows[3].note += "; first " + std::to_string(pcl_icp_scans) + " scan(s) only (slow)";
  if (pcl_gicp_scans < scans) rows[4].note += "; first " + std::to_string(pcl_gicp_scans) + " scan(s) only";
  std::printf("## Methods (%zu scans; PCL ICP's ratio compares the scans both ran)\n\n", scans);
  PrintRows(rows);
}

void RunScaling(const Flags& flags, const sim::RayCaster& caster,
                const registration::testing::SimSequenceSettings& sequence, const std::vector<SimScan>& mission) {
  const double pcl_icp_max_points = flags.GetDouble("pcl-icp-max-points");
  const RegistrationSettings p2plane;
  // Scaling: scan 1 at several angular steps, against the map of every other scan of the mission at its true pose, so
  // the crop is that of a mission under way.
  std::printf(
      "\n## Scan size (scan 1 against the map of the mission's %zu other scans; raw points into RegisterScan)\n\n",
      mission.size() - 1);
  std::printf(
      "| raw points | preprocessed | Vantage p2plane s (all) | CPU s (both cores) | preprocess | crop | kd-tree | "
      "align | "
      "gate | err mm | err deg | PCL ICP s (align) | err mm | PCL ICP ÷ Vantage (align) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  CombinedMap first;
  for (std::size_t i = 0; i < mission.size(); ++i) {
    if (i != 1)
      first.Put(std::to_string(i), registration::Preprocess(mission[i].points, p2plane.preprocess), mission[i].truth);
  }
  first.Reindex();  // a live map's merged index is kept up to date as scans arrive (and by RefineMission)
  for (const double millions : {0.25, 0.5, 1.0, 2.0}) {
    drivers::ScanSettings settings = sequence.scan;
    settings.horizontal_step_deg = settings.vertical_step_deg = StepForPoints(millions * 1e6);
    sim::SimScanner scanner(
        caster, [] { return Eigen::Isometry3d::Identity(); }, 99);
    const SimScan& scan = mission[1];
    const PointCloud raw = scanner.CaptureAt(scan.truth, settings).points;
    const double cpu_start_s = ProcessCpuSeconds();
    const RegistrationResult plane =
        RegisterScan({raw, false, scan.prior, scan.truth.translation().z()}, first, {}, p2plane);
    const double cpu_s = ProcessCpuSeconds() - cpu_start_s;
    const registration::RegistrationTimings& t = plane.timings;
    std::printf("| %zu | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.4f |", raw.size(),
                plane.preprocessed.size(), plane.quality.time_s, cpu_s, t.preprocess_s, t.crop_s, t.kdtree_s, t.icp_s,
                t.quality_s, TranslationDistance(plane.pose, scan.truth) * 1000,
                RotationAngleDeg(plane.pose, scan.truth));
    if (millions * 1e6 <= pcl_icp_max_points) {
      const registration::MapCrop crop = first.Crop(scan.prior.translation(), p2plane.crop_radius_m);
      const BaselineResult r = PclIcp(crop.points, StagesFor(plane.preprocessed, p2plane.icp), scan.prior);
      std::printf(" %.2f | %.3f | %.1f× |\n", r.seconds, TranslationDistance(r.pose, scan.truth) * 1000,
                  r.seconds / plane.timings.icp_s);
    } else {
      std::printf(" — | — | — (skipped above %.2g points) |\n", pcl_icp_max_points);
    }
    std::fflush(stdout);
  }
}

struct ChainErrors {
  double largest_mm = 0.0, largest_deg = 0.0, mean_mm = 0.0;
};

ChainErrors ErrorsOf(const std::vector<Eigen::Isometry3d>& poses, const std::vector<SimScan>& mission) {
  ChainErrors errors;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double mm = TranslationDistance(poses[i], mission[i].truth) * 1000;
    errors.largest_mm = std::max(errors.largest_mm, mm);
    errors.largest_deg = std::max(errors.largest_deg, RotationAngleDeg(poses[i], mission[i].truth));
    errors.mean_mm += mm / static_cast<double>(poses.size() - 1);
  }
  return errors;
}

// Multi-scan refinement on a whole mission: every scan registered against the map of the earlier ones at their
// registered poses (errors carry on, as in a real mission), then the pose graph over all overlapping pairs — once at
// the end, and after every scan with the map moved to the refined poses, as the service's RefineMission does.
void RunPoseGraph(const Flags& flags, const sim::World& world, const sim::RayCaster& caster) {
  registration::testing::SimSequenceSettings sequence;
  sequence.world = flags.Get("world");
  sequence.scans = static_cast<std::size_t>(flags.GetInt("graph-scans"));
  const double step_deg = drivers::PresetStepDeg(drivers::ResolutionPreset::kOneSixteenth);
  sequence.scan.horizontal_step_deg = sequence.scan.vertical_step_deg = step_deg;
  const std::vector<SimScan> mission = registration::testing::MakeSimSequence(world, caster, sequence);
  const RegistrationSettings settings;
  const registration::RefinementSettings refinement;

  std::vector<Eigen::Isometry3d> sequential = {mission[0].truth}, refined_each = {mission[0].truth};
  CombinedMap sequential_map, refined_map;
  const PointCloud first = registration::Preprocess(mission[0].points, settings.preprocess);
  sequential_map.Put("0", first, mission[0].truth);
  refined_map.Put("0", first, mission[0].truth);
  registration::PairEdgeCache each_cache;
  double register_s = 0.0, refine_each_s = 0.0;
  for (std::size_t i = 1; i < mission.size(); ++i) {
    const SimScan& scan = mission[i];
    const double height_m = scan.truth.translation().z();
    const RegistrationResult a = RegisterScan({scan.points, false, scan.prior, height_m}, sequential_map, {}, settings);
    register_s += a.quality.time_s;
    sequential_map.Put(std::to_string(i), a.preprocessed, a.pose);
    sequential.push_back(a.pose);

    const RegistrationResult b = RegisterScan({scan.points, false, scan.prior, height_m}, refined_map, {}, settings);
    refined_map.Put(std::to_string(i), b.preprocessed, b.pose);
    const auto start = std::chrono::steady_clock::now();
    const registration::RefinedPoses refined = registration::RefinePoses(refined_map, each_cache, refinement);
    for (std::size_t j = 0; j < refined.scan_ids.size(); ++j)
      refined_map.SetPose(refined.scan_ids[j], refined.poses[j]);
    refined_map.Reindex();  // as RefineMission does
    refine_each_s += Seconds(start);
    refined_each = refined.poses;
    std::fprintf(stderr, "graph scan %zu: sequential %.3f mm, refined after each %.3f mm, %zu edges\n", i,
                 TranslationDistance(a.pose, scan.truth) * 1000,
                 TranslationDistance(refined.poses.back(), scan.truth) * 1000, refined.edges);
  }
  auto start = std::chrono::steady_clock::now();
  registration::PairEdgeCache end_cache;
  const registration::RefinedPoses at_end = registration::RefinePoses(sequential_map, end_cache, refinement);
  const double refine_end_s = Seconds(start);

  std::printf(
      "\n## Pose graph (%s, %zu scans at the 1/16 preset, %.0f cm / %.0f° priors; sequential registration %.2f s/scan)"
      "\n\n| poses | largest err mm | largest err deg | mean err mm | edges (of pairs) | refinement s |\n"
      "|---|---|---|---|---|---|\n",
      sequence.world.c_str(), mission.size(), sequence.odometry_error_m * 100, sequence.odometry_error_deg,
      register_s / static_cast<double>(mission.size() - 1));
  const auto row = [&](const char* name, const ChainErrors& e, const std::string& edges, double seconds) {
    std::printf("| %s | %.3f | %.4f | %.3f | %s | %.2f |\n", name, e.largest_mm, e.largest_deg, e.mean_mm,
                edges.c_str(), seconds);
  };
  row("sequential only", ErrorsOf(sequential, mission), "—", 0.0);
  row("sequential, then one pose graph", ErrorsOf(at_end.poses, mission),
      std::to_string(at_end.edges) + " (" + std::to_string(end_cache.size()) + ")", refine_end_s);
  row("pose graph after every scan (map moved, as RefineMission)", ErrorsOf(refined_each, mission),
      std::to_string(each_cache.size()) + " pairs cached", refine_each_s);
  std::fflush(stdout);
}

// The real-lidar pair: does another registration reach the ground truth's roll? Vantage with the unit test's settings
// and PCL GICP with the same stages, from the test's 0.5 m / 5° guess and from the ground truth itself.
void RunKitti(const std::string& dir) {
  if (!std::ifstream(dir + "T_target_source.txt")) {
    std::printf("\n(KITTI pair not found in %s; skipped)\n", dir.c_str());
    return;
  }
  const PointCloud source = ReadPly(dir + "source.ply");
  const PointCloud target_cloud = ReadPly(dir + "target.ply");
  const Eigen::Isometry3d truth = replay::ReadPoseFile(dir + "T_target_source.txt");
  const double map_voxel_m = 0.1;
  const PointCloud target_points = VoxelDownsample(target_cloud, map_voxel_m);
  const registration::IcpTarget target(target_points.points, {}, map_voxel_m, registration::NormalSettings{15, 0.2});
  const registration::IcpSettings icp{
      .stages = {{.radius_m = 2.0, .max_iterations = 80, .source_voxel_m = 0.5},
                 {.radius_m = 1.0, .max_iterations = 50, .source_voxel_m = 0.3},
                 {.radius_m = 0.5, .max_iterations = 40, .source_voxel_m = 0.2},
                 {.radius_m = 0.25, .max_iterations = 40, .source_voxel_m = 0.1},
                 {.radius_m = 0.1, .max_iterations = 30, .source_voxel_m = 0.1}},
      .capture_stages = {},
  };
  Eigen::Isometry3d guess = truth;
  guess.linear() = Eigen::AngleAxisd(5.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()) * truth.linear();
  guess.translation() += Eigen::Vector3d(0.4, -0.3, 0.0);
  std::printf(
      "\n## KITTI pair (real lidar, %zu source points)\n\n| method | from | err mm | err deg | roll err deg |\n"
      "|---|---|---|---|---|\n",
      source.size());
  const auto row = [&](const char* method, const char* from, const Eigen::Isometry3d& pose) {
    const Eigen::Matrix3d residual = truth.linear().transpose() * pose.linear();
    const double roll_deg = std::atan2(residual(2, 1), residual(2, 2)) * 180.0 / M_PI;
    std::printf("| %s | %s | %.2f | %.4f | %.4f |\n", method, from, TranslationDistance(pose, truth) * 1000,
                RotationAngleDeg(pose, truth), roll_deg);
  };
  std::vector<BaselineStage> stages;
  for (const registration::IcpStage& stage : registration::StagesOf(icp)) {
    stages.push_back({stage.radius_m, stage.max_iterations, VoxelDownsample(source, stage.source_voxel_m).points});
  }
  for (const auto& [from, initial] : {std::pair<const char*, Eigen::Isometry3d>{"0.5 m / 5° guess", guess},
                                      std::pair<const char*, Eigen::Isometry3d>{"ground truth", truth}}) {
    row("Vantage point-to-plane", from, registration::AlignCoarseToFine(source.points, target, initial, icp).pose);
    row("PCL GICP", from, PclGicp(target_points.points, stages, initial).pose);
  }
  std::fflush(stdout);
}

}  // namespace
}  // namespace vantage::bench

int main(int argc, char** argv) {
  using vantage::FlagSpec;
  // As the service does (server/main.cpp): freed scan-sized buffers stay in the heap for the next registration.
  vantage::registration::KeepFreedMemoryForReuse();
  const vantage::Flags flags(
      argc, argv, "registration_bench: Vantage ICP vs PCL ICP/GICP/NDT on simulated TLS scans",
      {
          FlagSpec{"world", "lab", "sim world", ""},
          FlagSpec{"scans", "4", "scans registered (after the one that starts the map)", ""},
          FlagSpec{"methods", "1", "0: no method table", ""},
          FlagSpec{"scaling", "1", "0: no scan-size table", ""},
          FlagSpec{"graph-scans", "16", "scans of the pose-graph mission (0: none)", ""},
          FlagSpec{"kitti-dir", "../shared/data/kitti_pair/",
                   "the KITTI pair (source.ply, target.ply, T_target_source.txt); empty: none", ""},
          FlagSpec{"pcl-icp-scans", "1", "scans PCL ICP registers (it is slow)", ""},
          FlagSpec{"pcl-gicp-scans", "2", "scans PCL GICP registers", ""},
          FlagSpec{"pcl-icp-max-points", "250000", "largest raw scan PCL ICP runs on", ""},
      });
  return vantage::bench::Run(flags);
}
