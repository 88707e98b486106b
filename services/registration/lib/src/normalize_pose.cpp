#include "vantage/registration/normalize_pose.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "vantage/geometry/point_cloud_ops.hpp"

namespace vantage::registration {
namespace {

// The surface test of a floor candidate: its support in a band this many times wider may grow by at most this factor.
constexpr double kWideBand = 3.0;
constexpr double kMaxWideGain = 1.5;

bool WithinRadius(const Eigen::Vector3d& p, const NormalizePoseSettings& settings) {
  return p.head<2>().squaredNorm() <= settings.floor_search_radius_m * settings.floor_search_radius_m;
}

// The override: floor points near z = -height.
std::vector<Eigen::Vector3d> FloorBand(const PointCloud& scan, double scanner_height_m,
                                       const NormalizePoseSettings& settings) {
  std::vector<Eigen::Vector3d> floor;
  for (const Eigen::Vector3d& p : scan.points) {
    if (std::abs(p.z() + scanner_height_m) <= settings.floor_band_m && WithinRadius(p, settings)) floor.push_back(p);
  }
  return floor;
}

// From the data: RANSAC over the voxel-thinned scan for the best-supported plane that is horizontal (normal near the
// scanner's Z) and below the scanner; its support, to be refitted.
std::vector<Eigen::Vector3d> FloorByRansac(const PointCloud& scan, const NormalizePoseSettings& settings) {
  std::vector<Eigen::Vector3d> candidates;
  for (const Eigen::Vector3d& p : VoxelDownsample(scan, settings.floor_voxel_m).points) {
    if (WithinRadius(p, settings)) candidates.push_back(p);
  }
  // Samples from below the scanner's horizon only: every floor point near the robot is there, and a third of the
  // triples drawn from the whole scan would hit walls and ceiling.
  std::vector<std::size_t> below;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].z() < -settings.min_scanner_height_m) below.push_back(i);
  }
  std::vector<Eigen::Vector3d> best;
  if (below.size() < 3) return best;
  const double min_normal_z = std::cos(settings.max_floor_tilt_deg * M_PI / 180.0);
  std::mt19937_64 random(settings.seed);
  std::uniform_int_distribution<std::size_t> pick(0, below.size() - 1);
  std::size_t best_support = 0;
  Eigen::Vector3d best_normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  for (int iteration = 0; iteration < settings.floor_ransac_iterations; ++iteration) {
    const Eigen::Vector3d& a = candidates[below[pick(random)]];
    const Eigen::Vector3d& b = candidates[below[pick(random)]];
    const Eigen::Vector3d& c = candidates[below[pick(random)]];
    Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-9) continue;
    normal.normalize();
    if (normal.z() < 0) normal = -normal;
    if (normal.z() < min_normal_z) continue;
    // The scanner (the origin) must stand above the plane.
    if (-normal.dot(a) < settings.min_scanner_height_m) continue;
    std::size_t support = 0;
    std::size_t wide_support = 0;
    for (const Eigen::Vector3d& p : candidates) {
      const double distance_m = std::abs(normal.dot(p - a));
      if (distance_m <= settings.floor_ransac_inlier_m) ++support;
      if (distance_m <= kWideBand * settings.floor_ransac_inlier_m) ++wide_support;
    }
    // A surface keeps its support when the band widens; a plane slicing through walls (a stair well's corners) gains
    // in proportion to the band.
    if (support <= best_support || static_cast<double>(wide_support) > kMaxWideGain * static_cast<double>(support))
      continue;
    best_support = support;
    best_normal = normal;
    best_point = a;
  }
  if (best_support < settings.min_floor_voxels) return best;
  for (const Eigen::Vector3d& p : candidates) {
    if (std::abs(best_normal.dot(p - best_point)) <= settings.floor_ransac_inlier_m) best.push_back(p);
  }
  return best;
}

// T_level, Z part: floor candidates (band or RANSAC) → plane fit → refit with the scan's points near that plane.
bool FindFloor(const PointCloud& scan, double scanner_height_m, const NormalizePoseSettings& settings,
               NormalizedPose& result, Eigen::Vector3d& floor_centroid) {
  std::vector<Eigen::Vector3d> floor =
      scanner_height_m > 0.0 ? FloorBand(scan, scanner_height_m, settings) : FloorByRansac(scan, settings);
  Eigen::Vector3d normal;
  if (floor.size() < 3 || !FitPlane(floor, normal, floor_centroid)) return false;
  for (int refit = 0; refit < settings.floor_refits; ++refit) {
    if (normal.z() < 0) normal = -normal;
    floor.clear();
    for (const Eigen::Vector3d& p : scan.points) {
      if (std::abs(normal.dot(p - floor_centroid)) <= settings.floor_inlier_m && WithinRadius(p, settings)) {
        floor.push_back(p);
      }
    }
    if (floor.size() < 3 || !FitPlane(floor, normal, floor_centroid)) return false;
  }
  if (normal.z() < 0) normal = -normal;
  // A plane the scanner does not stand above is no floor (a band around a wrong height can catch a table's top).
  if (-normal.dot(floor_centroid) < settings.min_scanner_height_m) return false;
  result.floor_normal = normal;
  result.floor_points = floor.size();
  return true;
}

// T_perpendicular: the largest RANSAC plane that is vertical and spans at least the Z threshold.
bool FindDominantWall(const std::vector<Eigen::Vector3d>& levelled, const NormalizePoseSettings& settings,
                      NormalizedPose& result) {
  if (levelled.size() < 3) return false;
  std::mt19937_64 random(settings.seed);
  std::uniform_int_distribution<std::size_t> pick(0, levelled.size() - 1);
  std::vector<Eigen::Vector3d> best_inliers;
  std::vector<Eigen::Vector3d> inliers;
  std::vector<double> heights;
  for (int iteration = 0; iteration < settings.ransac_iterations; ++iteration) {
    const Eigen::Vector3d& a = levelled[pick(random)];
    const Eigen::Vector3d& b = levelled[pick(random)];
    const Eigen::Vector3d& c = levelled[pick(random)];
    Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-9) continue;
    normal.normalize();
    if (std::abs(normal.z()) > settings.max_wall_normal_z) continue;
    inliers.clear();
    for (const Eigen::Vector3d& p : levelled) {
      if (std::abs(normal.dot(p - a)) <= settings.wall_inlier_m) inliers.push_back(p);
    }
    if (inliers.size() <= best_inliers.size() || inliers.size() < settings.min_wall_inliers) continue;
    // Z variation by the 2nd–98th percentile, so a few stray points do not make a low plane look tall.
    heights.clear();
    for (const Eigen::Vector3d& p : inliers) heights.push_back(p.z());
    std::sort(heights.begin(), heights.end());
    const double extent = heights[heights.size() * 98 / 100] - heights[heights.size() * 2 / 100];
    if (extent < settings.min_wall_z_extent_m) continue;
    best_inliers.swap(inliers);
  }
  if (best_inliers.empty()) return false;
  Eigen::Vector3d normal, centroid;
  if (!FitPlane(best_inliers, normal, centroid)) return false;
  // Refit once with all points near the fitted plane, then keep the normal horizontal: the levelling is already
  // exact and a yaw-only T_perpendicular must not undo it.
  std::vector<Eigen::Vector3d> refit;
  for (const Eigen::Vector3d& p : levelled) {
    if (std::abs(normal.dot(p - centroid)) <= settings.wall_inlier_m) refit.push_back(p);
  }
  if (!FitPlane(refit, normal, centroid)) return false;
  normal.z() = 0.0;
  if (normal.norm() < 1e-9) return false;
  result.wall_normal = normal.normalized();
  result.wall_points = refit.size();
  return true;
}

}  // namespace

bool FitPlane(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& normal, Eigen::Vector3d& centroid) {
  if (points.size() < 3) return false;
  centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) covariance += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success) return false;
  normal = solver.eigenvectors().col(0).normalized();
  return true;
}

NormalizedPose NormalizePose(const PointCloud& scan, double scanner_height_m, const NormalizePoseSettings& settings) {
  NormalizedPose result;
  if (scan.size() < 3) {
    result.reason = "the scan has fewer than 3 points";
    return result;
  }
  // Step 1 (Z alignment): the floor's plane; T_level rotates its normal onto +Z. Without a floor (a street seen from
  // a bridge, a stair well) the scanner's own Z stands: the scan is left as it is, with a warning.
  Eigen::Vector3d floor_centroid;
  Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
  if (FindFloor(scan, scanner_height_m, settings, result, floor_centroid)) {
    level.linear() =
        Eigen::Quaterniond::FromTwoVectors(result.floor_normal, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // The floor goes to z = 0, so the scanner sits at its height above it (the planner relies on this).
    level.translation().z() = -(level.linear() * floor_centroid).z();
  } else {
    result.warning = scanner_height_m > 0.0
                         ? "no floor found near the given scanner height; the scan is left unlevelled"
                         : "no floor found below the scanner; the scan is left unlevelled";
  }

  // Step 2 (X alignment): RANSAC vertical planes on the levelled scan; the dominant wall's normal goes onto X.
  std::vector<Eigen::Vector3d> levelled;
  for (const Eigen::Vector3d& p : VoxelDownsample(scan, settings.wall_voxel_m).points) levelled.push_back(level * p);
  Eigen::Isometry3d perpendicular = Eigen::Isometry3d::Identity();
  if (FindDominantWall(levelled, settings, result)) {
    // Onto ±X, whichever is the smaller turn: both put the wall perpendicular to X.
    double yaw = -std::atan2(result.wall_normal.y(), result.wall_normal.x());
    if (yaw > M_PI / 2) yaw -= M_PI;
    if (yaw < -M_PI / 2) yaw += M_PI;
    perpendicular.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    const std::string no_wall = "no vertical plane spanning the Z threshold; the scan keeps its heading";
    result.warning += (result.warning.empty() ? "" : "; ") + no_wall;
  }

  // T_pose = T_perpendicular · T_level.
  result.scanner_pose = perpendicular * level;
  result.ok = true;
  return result;
}

}  // namespace vantage::registration
