#include "vantage/registration/quality_gate.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <Eigen/Eigenvalues>

#include "vantage/geometry/pose.hpp"

namespace vantage::registration {
namespace {

struct Tally {
  std::size_t inliers = 0;
  std::size_t overlapping = 0;
  double squared_residuals = 0.0;
  Eigen::Matrix<double, 6, 6> hessian = Eigen::Matrix<double, 6, 6>::Zero();

  Tally& operator+=(const Tally& other) {
    inliers += other.inliers;
    overlapping += other.overlapping;
    squared_residuals += other.squared_residuals;
    hessian += other.hessian;
    return *this;
  }
};

}  // namespace

RegistrationQuality MeasureQuality(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target,
                                   const Eigen::Isometry3d& pose, double final_radius_m, double first_radius_m) {
  RegistrationQuality quality;
  if (source.empty() || target.empty()) return quality;
  const Tally tally = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, source.size(), 1024), Tally{},
      [&](const tbb::blocked_range<std::size_t>& range, Tally partial) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const Eigen::Vector3d placed = pose * source[i];
          std::uint32_t index = 0;
          double distance_m = 0.0;
          if (!target.tree().Nearest(placed, first_radius_m, index, distance_m)) continue;
          if (!target.Compatible(index, placed, pose.translation())) continue;
          ++partial.overlapping;
          if (distance_m > final_radius_m + target.point_spacing_m()) continue;
          const Eigen::Vector3d& normal = target.normals()[index];
          if (normal.isZero()) continue;
          const double residual = normal.dot(placed - target.points()[index]);
          if (std::abs(residual) > final_radius_m) continue;
          ++partial.inliers;
          partial.squared_residuals += residual * residual;
          Eigen::Matrix<double, 6, 1> jacobian;
          jacobian << placed.cross(normal), normal;
          partial.hessian.noalias() += jacobian * jacobian.transpose();
        }
        return partial;
      },
      [](Tally a, const Tally& b) { return a += b; });
  const double n = static_cast<double>(source.size());
  quality.fitness = static_cast<double>(tally.inliers) / n;
  quality.overlap = static_cast<double>(tally.overlapping) / n;
  quality.hessian = tally.hessian;
  quality.inliers = tally.inliers;
  if (tally.inliers > 0) {
    const double inliers = static_cast<double>(tally.inliers);
    quality.inlier_rmse_m = std::sqrt(tally.squared_residuals / inliers);
    // Rotations are taken about the scan's own position so the eigenvalue does not grow with the distance of the
    // scanner from the mission origin.
    Eigen::Matrix<double, 6, 6> shift = Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Vector3d origin = pose.translation();
    shift.block<3, 3>(3, 0) = SkewSymmetric(origin);
    const Eigen::Matrix<double, 6, 6> local = shift.transpose() * tally.hessian * shift / inliers;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> solver(local, Eigen::EigenvaluesOnly);
    quality.min_hessian_eigenvalue = solver.eigenvalues()(0);
  }
  return quality;
}

double SurfaceNoiseM(const IcpTarget& target, std::size_t samples) {
  constexpr std::size_t kNeighbours = 8;
  if (target.empty() || samples == 0) return 0.0;
  const std::size_t step = std::max<std::size_t>(1, target.points().size() / samples);
  std::vector<double> residuals;
  std::array<std::uint32_t, kNeighbours + 1> indices{};
  std::array<double, kNeighbours + 1> squared{};
  for (std::size_t i = 0; i < target.points().size(); i += step) {
    const Eigen::Vector3d& normal = target.normals()[i];
    if (normal.isZero()) continue;
    const Eigen::Vector3d& point = target.points()[i];
    const std::size_t found = target.tree().KNearest(point, indices.size(), indices.data(), squared.data());
    for (std::size_t j = 1; j < found; ++j)
      residuals.push_back(std::abs(normal.dot(target.points()[indices[j]] - point)));
  }
  if (residuals.empty()) return 0.0;
  std::nth_element(residuals.begin(), residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2),
                   residuals.end());
  return 1.4826 * residuals[residuals.size() / 2];
}

void ApplyGate(const QualityGateSettings& settings, RegistrationQuality& quality) {
  std::string reason;
  const auto fail = [&](const std::string& why) { reason += (reason.empty() ? "" : "; ") + why; };
  if (quality.fitness < settings.min_fitness) {
    fail(fmt::format("fitness {:.3f} < {:.3f}", quality.fitness, settings.min_fitness));
  }
  if (quality.inlier_rmse_m > settings.max_inlier_rmse_m) {
    fail(fmt::format("inlier rmse {:.4f} m > {:.4f} m", quality.inlier_rmse_m, settings.max_inlier_rmse_m));
  }
  if (quality.overlap < settings.min_overlap) {
    fail(fmt::format("overlap {:.3f} < {:.3f}", quality.overlap, settings.min_overlap));
  }
  const double inliers_of_overlap = quality.overlap > 0.0 ? quality.fitness / quality.overlap : 0.0;
  if (inliers_of_overlap < settings.min_inliers_of_overlap) {
    fail(fmt::format("inliers {:.3f} of the overlapping points < {:.3f}", inliers_of_overlap,
                     settings.min_inliers_of_overlap));
  }
  if (quality.min_hessian_eigenvalue < settings.min_hessian_eigenvalue) {
    fail(fmt::format("degenerate geometry: min hessian eigenvalue {:.2e} < {:.2e}", quality.min_hessian_eigenvalue,
                     settings.min_hessian_eigenvalue));
  }
  quality.passed = reason.empty();
  quality.reason = reason;
}

}  // namespace vantage::registration
