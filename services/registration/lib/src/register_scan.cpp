#include "vantage/registration/register_scan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include "vantage/geometry/pose.hpp"
#include "vantage/geometry/settings_check.hpp"
#include "vantage/geometry/voxel_key.hpp"

namespace vantage::registration {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<Eigen::Vector3d> WithinHorizontalRange(const PointCloud& cloud, double radius_m) {
  std::vector<Eigen::Vector3d> near;
  near.reserve(cloud.size());
  for (const Eigen::Vector3d& p : cloud.points) {
    if (p.head<2>().squaredNorm() <= radius_m * radius_m) near.push_back(p);
  }
  return near;
}

}  // namespace

std::optional<std::string> RegistrationSettings::Validate() const {
  SettingsCheck check;
  check.Range("preprocess.min_range_m", preprocess.min_range_m, 0.0, 1000.0, "m")
      .Above("preprocess.max_range_m", preprocess.max_range_m, 0.0, 1000.0, "m")
      .Require(preprocess.min_range_m < preprocess.max_range_m,
               "preprocess.min_range_m must be below preprocess.max_range_m")
      .Range("preprocess.voxel_m", preprocess.voxel_m, 0.0, 1.0, "m (0: no voxel filter)")
      .Count("preprocess.outlier_neighbours", static_cast<std::uint64_t>(std::max(preprocess.outlier_neighbours, 0)), 1,
             100, "neighbours")
      .Above("preprocess.outlier_std_ratio", preprocess.outlier_std_ratio, 0.0, 100.0, "standard deviations")
      .Above("normalize.floor_voxel_m", normalize.floor_voxel_m, 0.0, 10.0, "m")
      .Above("normalize.floor_ransac_inlier_m", normalize.floor_ransac_inlier_m, 0.0, 1.0, "m")
      .Count("normalize.floor_ransac_iterations",
             static_cast<std::uint64_t>(std::max(normalize.floor_ransac_iterations, 0)), 1, 1'000'000, "iterations")
      .Range("normalize.max_floor_tilt_deg", normalize.max_floor_tilt_deg, 0.0, 60.0, "deg")
      .Range("normalize.min_scanner_height_m", normalize.min_scanner_height_m, 0.0, 10.0, "m")
      .Above("normalize.floor_band_m", normalize.floor_band_m, 0.0, 10.0, "m")
      .Above("normalize.floor_search_radius_m", normalize.floor_search_radius_m, 0.0, 1000.0, "m")
      .Above("normalize.wall_inlier_m", normalize.wall_inlier_m, 0.0, 1.0, "m")
      .Count("normalize.ransac_iterations", static_cast<std::uint64_t>(std::max(normalize.ransac_iterations, 0)), 1,
             1'000'000, "iterations")
      .Nested("icp", icp.Validate())
      .Count("ndt.resolutions_m", ndt.resolutions_m.size(), 1, 8, "resolutions");
  for (std::size_t i = 0; i < ndt.resolutions_m.size(); ++i) {
    check.Above(fmt::format("ndt.resolutions_m[{}]", i), ndt.resolutions_m[i], 0.0, 10.0, "m");
  }
  check.Count("ndt.max_iterations", static_cast<std::uint64_t>(std::max(ndt.max_iterations, 0)), 1, 1000, "iterations")
      .Above("ndt.step_size_m", ndt.step_size_m, 0.0, 10.0, "m")
      .Range("ndt.source_voxel_m", ndt.source_voxel_m, 0.0, 2.0, "m")
      .Range("ndt.target_voxel_m", ndt.target_voxel_m, 0.0, 2.0, "m")
      .Nested("ndt_refinement", ndt_refinement.Validate())
      .Range("gate.min_fitness", gate.min_fitness, 0.0, 1.0, "(a share of the scan's points)")
      .Above("gate.max_inlier_rmse_m", gate.max_inlier_rmse_m, 0.0, 10.0, "m")
      .Range("gate.min_overlap", gate.min_overlap, 0.0, 1.0, "(a share of the scan's points)")
      .Range("gate.min_inliers_of_overlap", gate.min_inliers_of_overlap, 0.0, 1.0, "(a share of the overlap)")
      .Range("gate.min_hessian_eigenvalue", gate.min_hessian_eigenvalue, 0.0, 1e9, "(per inlier)")
      .Above("gate.max_prior_translation_m", gate.max_prior_translation_m, 0.0, 1000.0, "m")
      .Above("gate.max_prior_rotation_deg", gate.max_prior_rotation_deg, 0.0, 180.0, "deg")
      .Above("crop_radius_m", crop_radius_m, 0.0, 1000.0, "m");
  return check.error();
}

RegistrationResult RegisterScan(const ScanToRegister& scan, const CombinedMap& map,
                                const std::vector<std::string>& map_scan_ids, const RegistrationSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  RegistrationResult result;
  // 3.2.3: range and noise filtering in the scanner frame.
  result.preprocessed = Preprocess(scan.points, settings.preprocess);
  result.timings.preprocess_s = SecondsSince(start);

  if (scan.first_scan) {
    // 3.2.3: the first scan is pose-normalized (T_pose = T_perpendicular · T_level) and becomes the reference.
    const NormalizedPose normalized = NormalizePose(result.preprocessed, scan.scanner_height_m, settings.normalize);
    result.pose = normalized.scanner_pose;
    result.quality.fitness = normalized.ok ? 1.0 : 0.0;
    result.quality.overlap = normalized.ok ? 1.0 : 0.0;
    result.quality.passed = normalized.ok;
    result.quality.reason = normalized.reason;
    if (!normalized.warning.empty()) spdlog::warn("event=first_scan_normalization warning=\"{}\"", normalized.warning);
    if (normalized.ok) {
      spdlog::info("event=first_scan_normalized floor_from={} floor_points={} scanner_z_m={:.3f} wall_points={}",
                   scan.scanner_height_m > 0.0 ? "given_height" : "data", normalized.floor_points,
                   normalized.scanner_pose.translation().z(), normalized.wall_points);
    }
    result.quality.time_s = SecondsSince(start);
    result.timings.normalize_s = result.quality.time_s - result.timings.preprocess_s;
    return result;
  }

  // Algorithm 1, line 2: T_current = T_coarse, the odometry prior.
  result.pose = scan.prior;
  // The mission frame has its floor at z = 0 (normalization), so a prior from a planar base that left z at 0 is
  // corrected to the scanner height when one is given; ICP's first radius could not bridge that.
  if (scan.scanner_height_m > 0.0 && !settings.icp.stages.empty() &&
      std::abs(result.pose.translation().z() - scan.scanner_height_m) > settings.icp.stages.front().radius_m) {
    result.pose.translation().z() = scan.scanner_height_m;
  }
  const Eigen::Isometry3d prior = result.pose;
  // Line 3: crop the combined map around the robot's position.
  auto step = std::chrono::steady_clock::now();
  MapCrop crop = map.Crop(result.pose.translation(), settings.crop_radius_m, map_scan_ids);
  result.timings.crop_s = SecondsSince(step);
  if (crop.points.empty()) {
    result.quality.reason = "the combined map has no points around the prior";
    result.quality.time_s = SecondsSince(start);
    return result;
  }
  step = std::chrono::steady_clock::now();
  const IcpTarget target(std::move(crop.points), std::move(crop.normals), map.settings().voxel_m, {},
                         /*normals_face_scanners=*/true);
  result.timings.kdtree_s = SecondsSince(step);
  const std::vector<Eigen::Vector3d> source = WithinHorizontalRange(result.preprocessed, settings.crop_radius_m);

  // Lines 4–7: ICP at radii [0.3, 0.1, 0.05, 0.02, 0.01] m, each stage seeded by the previous; or NDT, then the fine
  // ICP stages.
  step = std::chrono::steady_clock::now();
  const bool ndt_first = settings.method == RegistrationMethod::kNdt;
  // The schedule and the gate fitted to the data: no radius inside the map's surface noise (see QualityGateSettings).
  const double noise_m = SurfaceNoiseM(target, settings.gate.noise_samples);
  const double min_radius_m = settings.gate.noise_radius_factor * noise_m;
  IcpSettings icp_settings = ndt_first ? settings.ndt_refinement : settings.icp;
  for (IcpStage& stage : icp_settings.stages) stage.radius_m = std::max(stage.radius_m, min_radius_m);
  QualityGateSettings gate = settings.gate;
  gate.max_inlier_rmse_m = std::max(gate.max_inlier_rmse_m, settings.gate.max_rmse_of_noise * noise_m);
  int iterations = 0;
  Eigen::Isometry3d icp_initial = result.pose;
  bool aligned = true;
  if (ndt_first) {
    const NdtResult ndt = AlignNdt(source, target.points(), result.pose, settings.ndt);
    icp_initial = ndt.pose;
    iterations += ndt.iterations;
    aligned = ndt.ok;
  }
  const IcpResult icp = AlignCoarseToFine(source, target, icp_initial, icp_settings);
  result.pose = icp.pose;
  iterations += icp.iterations;
  result.timings.icp_s = SecondsSince(step);
  step = std::chrono::steady_clock::now();

  // Quality figures at the final pose, on the final stage's source sampling; then the gate. The overlap radius is
  // BIMBot's first (0.3 m) whichever method ran, so the figures compare.
  const IcpStage& final_stage = icp_settings.stages.back();
  const std::vector<Eigen::Vector3d> final_source = VoxelSample(source, final_stage.source_voxel_m);
  result.quality = MeasureQuality(final_source, target, result.pose, final_stage.radius_m,
                                  std::max(settings.icp.stages.front().radius_m, min_radius_m));
  result.quality.iterations = iterations;
  ApplyGate(gate, result.quality);
  spdlog::info("event=registration_scale surface_noise_m={:.4f} final_radius_m={:.4f} max_inlier_rmse_m={:.4f}",
               noise_m, final_stage.radius_m, gate.max_inlier_rmse_m);
  result.timings.quality_s = SecondsSince(step);
  const auto fail = [&](const std::string& why) {
    result.quality.passed = false;
    result.quality.reason = why + (result.quality.reason.empty() ? std::string() : "; " + result.quality.reason);
  };
  if (!icp.ok) fail("ICP ran out of correspondences");
  if (!aligned) fail("NDT did not converge");
  const double moved_m = TranslationDistance(result.pose, prior);
  const double moved_deg = RotationAngleDeg(result.pose, prior);
  if (moved_m > settings.gate.max_prior_translation_m || moved_deg > settings.gate.max_prior_rotation_deg) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "aligned %.2f m / %.1f deg away from its prior (at most %.2f m / %.1f deg): likely a wrong but "
                  "alike fit (a symmetric room)",
                  moved_m, moved_deg, settings.gate.max_prior_translation_m, settings.gate.max_prior_rotation_deg);
    fail(why);
  }
  result.quality.time_s = SecondsSince(start);
  return result;
}

}  // namespace vantage::registration
