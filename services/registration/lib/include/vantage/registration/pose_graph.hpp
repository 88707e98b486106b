#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vantage::registration {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// A relative-pose measurement between two scans: `measured` = T_from⁻¹ · T_to (the pose of scan `to` in the frame of
// scan `from`), with its information matrix in the frame of `to`, [rotation, translation] order.
struct PoseGraphEdge {
  std::size_t from = 0;
  std::size_t to = 0;
  Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
  Matrix6d information = Matrix6d::Identity();
};

struct PoseGraphSettings {
  int max_iterations = 30;
  // Stops when the largest pose update is below these.
  double converged_translation_m = 1e-7;
  double converged_rotation_rad = 1e-8;
};

struct PoseGraphResult {
  std::vector<Eigen::Isometry3d> poses;
  int iterations = 0;
  double initial_cost = 0.0;  // Σ eᵀ Ω e over edges
  double final_cost = 0.0;
};

// The residual of an edge at the given poses: rotation vector and translation of measured⁻¹ · T_from⁻¹ · T_to.
Vector6d EdgeResidual(const PoseGraphEdge& edge, const Eigen::Isometry3d& from, const Eigen::Isometry3d& to);

// The adjoint of a pose for [rotation, translation] twists: Exp(Ad(T)·ξ) = T · Exp(ξ) · T⁻¹.
Matrix6d Adjoint(const Eigen::Isometry3d& pose);

// Gauss–Newton on SE(3) (left perturbations T ← Exp(δ)·T) over all poses but the first, which fixes the gauge (the
// mission frame is the first scan's normalized frame).
PoseGraphResult OptimizePoseGraph(std::vector<Eigen::Isometry3d> poses, const std::vector<PoseGraphEdge>& edges,
                                  const PoseGraphSettings& settings = {});

}  // namespace vantage::registration
