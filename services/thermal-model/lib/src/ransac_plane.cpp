#include "vantage/thermal_model/ransac_plane.hpp"

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

namespace vantage::thermal_model {

std::optional<PlaneFit> FitPlane(const VoxelMap& map, const std::vector<std::uint64_t>& keys) {
  if (keys.empty()) return std::nullopt;
  const double voxel_m = map.voxel_m();
  PointSums sums;
  sums.origin = VoxelCorner(keys.front(), voxel_m);
  ConstVoxelLookup lookup(map);
  for (const std::uint64_t key : keys) {
    const Voxel* voxel = lookup.Find(key);
    if (voxel != nullptr) sums.Add(*voxel, voxel_m);
  }
  if (sums.count < 3.0) return std::nullopt;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(sums.Covariance());
  Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
  if (normal.dot(sums.view) < 0.0) normal = -normal;
  PlaneFit fit;
  fit.normal = normal;
  const Eigen::Vector3d mean = sums.Mean();
  fit.offset_m = normal.dot(mean);
  fit.points = static_cast<std::uint64_t>(sums.count);
  // Σ (n·(p − mean))² / N is nᵀ C n: the smallest eigenvalue.
  fit.rmse_m = std::sqrt(std::max(0.0, solver.eigenvalues()[0]));
  return fit;
}

namespace {

void CollectInliers(const VoxelMap& map, const std::vector<std::uint64_t>& region, const Eigen::Vector3d& normal,
                    double offset_m, double distance_m, std::vector<std::uint64_t>& inliers) {
  inliers.clear();
  ConstVoxelLookup lookup(map);
  for (const std::uint64_t key : region) {
    const Voxel* voxel = lookup.Find(key);
    if (voxel != nullptr && std::abs(normal.dot(voxel->attributes.centroid) - offset_m) <= distance_m) {
      inliers.push_back(key);
    }
  }
}

}  // namespace

std::optional<PlaneFit> RansacPlane(const VoxelMap& map, const std::vector<std::uint64_t>& region, double distance_m,
                                    int iterations, std::vector<std::uint64_t>& inliers) {
  inliers.clear();
  if (region.size() < 3) return std::nullopt;
  std::vector<Eigen::Vector3d> centroids;
  centroids.reserve(region.size());
  ConstVoxelLookup lookup(map);
  for (const std::uint64_t key : region) centroids.push_back(lookup.Find(key)->attributes.centroid);
  // Scoring every hypothesis on at most this many centroids keeps a floor's RANSAC in milliseconds; the winner is
  // refitted on all of them.
  constexpr std::size_t kScoredCentroids = 2000;
  const std::size_t stride = std::max<std::size_t>(1, centroids.size() / kScoredCentroids);

  std::mt19937_64 generator(region.front());
  const auto draw = [&]() { return static_cast<std::size_t>(generator() % centroids.size()); };
  Eigen::Vector3d best_normal = Eigen::Vector3d::UnitZ();
  double best_offset = 0.0;
  std::size_t best_score = 0;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const Eigen::Vector3d& a = centroids[draw()];
    const Eigen::Vector3d& b = centroids[draw()];
    const Eigen::Vector3d& c = centroids[draw()];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double norm = cross.norm();
    if (norm < 1e-12) continue;
    const Eigen::Vector3d normal = cross / norm;
    const double offset = normal.dot(a);
    std::size_t score = 0;
    for (std::size_t i = 0; i < centroids.size(); i += stride) {
      if (std::abs(normal.dot(centroids[i]) - offset) <= distance_m) ++score;
    }
    if (score > best_score) {
      best_score = score;
      best_normal = normal;
      best_offset = offset;
    }
  }
  if (best_score < 3) return std::nullopt;
  CollectInliers(map, region, best_normal, best_offset, distance_m, inliers);
  std::optional<PlaneFit> fit = FitPlane(map, inliers);
  if (!fit) return std::nullopt;
  CollectInliers(map, region, fit->normal, fit->offset_m, distance_m, inliers);
  fit = FitPlane(map, inliers);
  if (!fit || inliers.size() < 3) return std::nullopt;
  return fit;
}

}  // namespace vantage::thermal_model
