#include "vantage/registration/normals.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Eigenvalues>

namespace vantage::registration {

std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& points, const PointKdTree& tree,
                                             const NormalSettings& settings) {
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  const std::size_t k = static_cast<std::size_t>(settings.neighbours);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1024), [&](const auto& range) {
    std::vector<std::uint32_t> indices(k);
    std::vector<double> squared_distances(k);
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const std::size_t found = tree.KNearest(points[i], k, indices.data(), squared_distances.data());
      if (found < 3) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (std::size_t j = 0; j < found; ++j) mean += points[indices[j]];
      mean /= static_cast<double>(found);
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      for (std::size_t j = 0; j < found; ++j) {
        const Eigen::Vector3d d = points[indices[j]] - mean;
        covariance += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
      solver.computeDirect(covariance);
      const Eigen::Vector3d eigenvalues = solver.eigenvalues();
      const double total = eigenvalues.sum();
      if (total <= 0.0 || eigenvalues(0) / total > settings.max_curvature) continue;
      if (eigenvalues(1) < settings.min_middle_to_largest * eigenvalues(2)) continue;
      normals[i] = solver.eigenvectors().col(0).normalized();
    }
  });
  return normals;
}

void OrientTowardViewpoint(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint,
                           std::vector<Eigen::Vector3d>& normals) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!SeesFrontSide(normals[i], points[i], viewpoint)) normals[i] = -normals[i];
  }
}

}  // namespace vantage::registration
