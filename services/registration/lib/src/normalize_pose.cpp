#include "vantage/registration/normalize_pose.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "vantage/geometry/point_cloud_ops.hpp"

namespace vantage::registration {
namespace {

// T_level, Z part: floor points near z = -height → plane fit → refit with the points near that plane.
bool FindFloor(const PointCloud& scan, double scanner_height_m, const NormalizePoseSettings& settings,
               NormalizedPose& result, Eigen::Vector3d& floor_centroid) {
  std::vector<Eigen::Vector3d> floor;
  const double radius_squared = settings.floor_search_radius_m * settings.floor_search_radius_m;
  for (const Eigen::Vector3d& p : scan.points) {
    if (std::abs(p.z() + scanner_height_m) <= settings.floor_band_m && p.head<2>().squaredNorm() <= radius_squared) {
      floor.push_back(p);
    }
  }
  Eigen::Vector3d normal;
  if (floor.size() < 3 || !FitPlane(floor, normal, floor_centroid)) return false;
  for (int refit = 0; refit < settings.floor_refits; ++refit) {
    if (normal.z() < 0) normal = -normal;
    floor.clear();
    for (const Eigen::Vector3d& p : scan.points) {
      if (std::abs(normal.dot(p - floor_centroid)) <= settings.floor_inlier_m) floor.push_back(p);
    }
    if (floor.size() < 3 || !FitPlane(floor, normal, floor_centroid)) return false;
  }
  if (normal.z() < 0) normal = -normal;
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
  // Step 1 (Z alignment): floor from the scanner height, plane fit, T_level rotates its normal onto +Z.
  Eigen::Vector3d floor_centroid;
  if (!FindFloor(scan, scanner_height_m, settings, result, floor_centroid)) {
    result.reason = "no floor found near the scanner height";
    return result;
  }
  Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
  level.linear() = Eigen::Quaterniond::FromTwoVectors(result.floor_normal, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The floor goes to z = 0, so the scanner sits at its height above it (the planner relies on this).
  level.translation().z() = -(level.linear() * floor_centroid).z();

  // Step 2 (X alignment): RANSAC vertical planes on the levelled scan; the dominant wall's normal goes onto X.
  std::vector<Eigen::Vector3d> levelled;
  for (const Eigen::Vector3d& p : VoxelDownsample(scan, settings.wall_voxel_m).points) levelled.push_back(level * p);
  if (!FindDominantWall(levelled, settings, result)) {
    result.reason = "no vertical plane spanning the Z threshold";
    return result;
  }
  // Onto ±X, whichever is the smaller turn: both put the wall perpendicular to X.
  double yaw = -std::atan2(result.wall_normal.y(), result.wall_normal.x());
  if (yaw > M_PI / 2) yaw -= M_PI;
  if (yaw < -M_PI / 2) yaw += M_PI;
  Eigen::Isometry3d perpendicular = Eigen::Isometry3d::Identity();
  perpendicular.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();

  // T_pose = T_perpendicular · T_level.
  result.scanner_pose = perpendicular * level;
  result.ok = true;
  return result;
}

}  // namespace vantage::registration
