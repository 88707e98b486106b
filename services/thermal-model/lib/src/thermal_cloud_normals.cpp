#include "thermal_cloud_normals.hpp"

#include <absl/container/flat_hash_map.h>

#include <Eigen/Eigenvalues>

#include "vantage/geometry/voxel_key.hpp"

namespace vantage::thermal_model {

std::vector<Eigen::Vector3f> CoarseNormals(const std::vector<Eigen::Vector3d>& points_scanner, double voxel_m) {
  struct Moments {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    int count = 0;
    Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  };
  absl::flat_hash_map<std::uint64_t, Moments> cubes;
  for (std::size_t i = 0; i < points_scanner.size(); ++i) {
    Moments& moments = cubes[PackedVoxelKey(points_scanner[i], voxel_m)];
    moments.sum += points_scanner[i];
    moments.outer += points_scanner[i] * points_scanner[i].transpose();
    ++moments.count;
  }
  for (auto& [key, moments] : cubes) {
    if (moments.count < 5) continue;
    const Eigen::Vector3d mean = moments.sum / moments.count;
    const Eigen::Matrix3d covariance = moments.outer / moments.count - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    // A flat patch: the smallest spread well below the middle one.
    if (solver.eigenvalues()(0) > 0.1 * solver.eigenvalues()(1)) continue;
    Eigen::Vector3d normal = solver.eigenvectors().col(0);
    if (normal.dot(mean) > 0) normal = -normal;
    moments.normal = normal.cast<float>();
  }
  std::vector<Eigen::Vector3f> normals(points_scanner.size());
  for (std::size_t i = 0; i < points_scanner.size(); ++i)
    normals[i] = cubes.find(PackedVoxelKey(points_scanner[i], voxel_m))->second.normal;
  return normals;
}

}  // namespace vantage::thermal_model
