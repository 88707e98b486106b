#include "vantage/registration/register_scan.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "vantage/geometry/pose.hpp"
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
    result.quality.time_s = SecondsSince(start);
    result.timings.normalize_s = result.quality.time_s - result.timings.preprocess_s;
    return result;
  }

  // Algorithm 1, line 2: T_current = T_coarse, the odometry prior.
  result.pose = scan.prior;
  // The mission frame has its floor at z = 0 (normalization), so a prior from a planar base that left z at 0 is
  // corrected to the scanner height; ICP's first radius could not bridge that.
  if (scan.scanner_height_m > 0.0 && !settings.icp.radii_m.empty() &&
      std::abs(result.pose.translation().z() - scan.scanner_height_m) > settings.icp.radii_m.front()) {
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
  const IcpSettings& icp_settings = ndt_first ? settings.ndt_refinement : settings.icp;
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
  const std::vector<Eigen::Vector3d> final_source =
      icp_settings.source_voxel_m.empty() ? source : VoxelSample(source, icp_settings.source_voxel_m.back());
  result.quality =
      MeasureQuality(final_source, target, result.pose, icp_settings.radii_m.back(), settings.icp.radii_m.front());
  result.quality.iterations = iterations;
  ApplyGate(settings.gate, result.quality);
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
