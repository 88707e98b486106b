#include "vantage/registration/icp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <Eigen/Cholesky>

#include "vantage/geometry/voxel_key.hpp"

#include "vantage/geometry/pose.hpp"
#include "vantage/geometry/settings_check.hpp"

namespace vantage::registration {
namespace {

// Adds the contribution of one source point (already at the current pose) to the normal equations.
void Accumulate(const Eigen::Vector3d& placed, const Eigen::Vector3d& scanner_origin, const IcpTarget& target,
                double radius_m, double kernel_scale_m, IcpMetric metric, NormalEquations& into) {
  std::uint32_t index = 0;
  double distance_m = 0.0;
  if (!target.tree().Nearest(placed, radius_m + target.point_spacing_m(), index, distance_m)) return;
  if (!target.Compatible(index, placed, scanner_origin)) return;
  const Eigen::Vector3d& matched = target.points()[index];
  const auto weight_of = [&](double squared_residual) {
    const double x = 1.0 + squared_residual / (kernel_scale_m * kernel_scale_m);
    return 1.0 / (x * x);  // Geman–McClure
  };
  if (metric == IcpMetric::kPointToPlane) {
    const Eigen::Vector3d& normal = target.normals()[index];
    if (normal.isZero()) return;
    const double residual = normal.dot(placed - matched);
    if (std::abs(residual) > radius_m) return;
    Eigen::Matrix<double, 6, 1> jacobian;
    jacobian << placed.cross(normal), normal;
    const double weight = weight_of(residual * residual);
    into.hessian.noalias() += weight * jacobian * jacobian.transpose();
    into.gradient.noalias() += weight * residual * jacobian;
    into.weighted_squared_residuals += weight * residual * residual;
    into.weight_sum += weight;
  } else {
    if (distance_m > radius_m) return;
    const Eigen::Vector3d residual = placed - matched;
    Eigen::Matrix<double, 3, 6> jacobian;
    jacobian << -SkewSymmetric(placed), Eigen::Matrix3d::Identity();
    const double weight = weight_of(residual.squaredNorm());
    into.hessian.noalias() += weight * jacobian.transpose() * jacobian;
    into.gradient.noalias() += weight * jacobian.transpose() * residual;
    into.weighted_squared_residuals += weight * residual.squaredNorm();
    into.weight_sum += weight;
  }
  ++into.correspondences;
}

}  // namespace

Eigen::Isometry3d ExpUpdate(const Eigen::Matrix<double, 6, 1>& delta) {
  Eigen::Isometry3d update = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d rotation = delta.head<3>();
  const double angle = rotation.norm();
  if (angle > 0.0) update.linear() = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
  update.translation() = delta.tail<3>();
  return update;
}

IcpTarget::IcpTarget(std::vector<Eigen::Vector3d> points, std::vector<Eigen::Vector3d> normals, double point_spacing_m,
                     const NormalSettings& normal_settings, bool normals_face_scanners)
    : points_(std::move(points)),
      normals_(std::move(normals)),
      tree_(std::make_unique<PointKdTree>(points_)),
      point_spacing_m_(point_spacing_m),
      normals_face_scanners_(normals_face_scanners) {
  if (normals_.empty()) {
    normals_ = EstimateNormals(points_, *tree_, normal_settings);
    normals_face_scanners_ = false;
  }
  if (normals_.size() != points_.size()) throw std::invalid_argument("IcpTarget: one normal per point");
}

NormalEquations& NormalEquations::operator+=(const NormalEquations& other) {
  hessian += other.hessian;
  gradient += other.gradient;
  weighted_squared_residuals += other.weighted_squared_residuals;
  weight_sum += other.weight_sum;
  correspondences += other.correspondences;
  return *this;
}

NormalEquations LinearizeSerial(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target,
                                const Eigen::Isometry3d& pose, double radius_m, const IcpSettings& settings) {
  NormalEquations equations;
  const double kernel_scale_m = radius_m * settings.kernel_scale_of_radius;
  for (const Eigen::Vector3d& point : source) {
    Accumulate(pose * point, pose.translation(), target, radius_m, kernel_scale_m, settings.metric, equations);
  }
  return equations;
}

NormalEquations LinearizeParallel(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target,
                                  const Eigen::Isometry3d& pose, double radius_m, const IcpSettings& settings) {
  const double kernel_scale_m = radius_m * settings.kernel_scale_of_radius;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, source.size(), 1024), NormalEquations{},
      [&](const tbb::blocked_range<std::size_t>& range, NormalEquations partial) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          Accumulate(pose * source[i], pose.translation(), target, radius_m, kernel_scale_m, settings.metric, partial);
        }
        return partial;
      },
      [](NormalEquations a, const NormalEquations& b) { return a += b; });
}

IcpStageReport AlignStage(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target, double radius_m,
                          int max_iterations, const IcpSettings& settings, Eigen::Isometry3d& pose) {
  IcpStageReport report;
  report.radius_m = radius_m;
  report.source_points = source.size();
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const NormalEquations equations = LinearizeParallel(source, target, pose, radius_m, settings);
    report.correspondences = equations.correspondences;
    if (equations.correspondences < settings.min_correspondences) break;
    ++report.iterations;
    // Gauss–Newton step; LDLT copes with the rank-deficient Hessian of a degenerate scene (it is reported, not hidden).
    const Eigen::Matrix<double, 6, 1> delta = equations.hessian.ldlt().solve(-equations.gradient);
    if (!delta.allFinite()) break;
    pose = ExpUpdate(delta) * pose;
    if (delta.head<3>().norm() < settings.converged_rotation_rad &&
        delta.tail<3>().norm() < settings.converged_translation_m) {
      report.converged = true;
      break;
    }
  }
  return report;
}

std::optional<std::string> IcpSettings::Validate() const {
  SettingsCheck check;
  check.Count("stages", stages.size(), 1, 16, "stages").Count("capture_stages", capture_stages.size(), 0, 16, "stages");
  const auto check_stages = [&](const std::vector<IcpStage>& schedule, const std::string& name) {
    for (std::size_t i = 0; i < schedule.size(); ++i) {
      const std::string field = fmt::format("{}[{}].", name, i);
      check.Above(field + "radius_m", schedule[i].radius_m, 0.0, 10.0, "m")
          .Count(field + "max_iterations", static_cast<std::uint64_t>(std::max(schedule[i].max_iterations, 0)), 1, 1000,
                 "iterations")
          .Range(field + "source_voxel_m", schedule[i].source_voxel_m, 0.0, 2.0, "m (0: the source as given)");
    }
  };
  check_stages(capture_stages, "capture_stages");
  check_stages(stages, "stages");
  check.Above("kernel_scale_of_radius", kernel_scale_of_radius, 0.0, 100.0, "(a share of the stage radius)")
      .Above("converged_translation_m", converged_translation_m, 0.0, 1.0, "m")
      .Above("converged_rotation_rad", converged_rotation_rad, 0.0, 1.0, "rad")
      .Count("min_correspondences", min_correspondences, 6, 100'000'000, "correspondences");
  return check.error();
}

std::vector<IcpStage> StagesOf(const IcpSettings& settings) {
  std::vector<IcpStage> schedule = settings.capture_stages;
  schedule.insert(schedule.end(), settings.stages.begin(), settings.stages.end());
  return schedule;
}

IcpResult AlignCoarseToFine(const std::vector<Eigen::Vector3d>& source, const IcpTarget& target,
                            const Eigen::Isometry3d& initial, const IcpSettings& settings) {
  const std::vector<IcpStage> stages = StagesOf(settings);
  IcpResult result;
  result.pose = initial;
  std::vector<Eigen::Vector3d> stage_source;
  double stage_voxel_m = -1.0;
  for (const IcpStage& stage : stages) {
    if (stage.source_voxel_m != stage_voxel_m) {
      stage_source = VoxelSample(source, stage.source_voxel_m);
      stage_voxel_m = stage.source_voxel_m;
    }
    const IcpStageReport report =
        AlignStage(stage_source, target, stage.radius_m, stage.max_iterations, settings, result.pose);
    result.iterations += report.iterations;
    result.stages.push_back(report);
    if (report.correspondences < settings.min_correspondences) {
      result.ok = false;
      break;
    }
  }
  return result;
}

}  // namespace vantage::registration
