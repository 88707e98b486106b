#include "vantage/registration/pose_graph.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "vantage/geometry/pose.hpp"
#include "vantage/registration/icp.hpp"

namespace vantage::registration {
namespace {

double Cost(const std::vector<Eigen::Isometry3d>& poses, const std::vector<PoseGraphEdge>& edges) {
  double cost = 0.0;
  for (const PoseGraphEdge& edge : edges) {
    const Vector6d e = EdgeResidual(edge, poses[edge.from], poses[edge.to]);
    cost += e.dot(edge.information * e);
  }
  return cost;
}

}  // namespace

Vector6d EdgeResidual(const PoseGraphEdge& edge, const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) {
  const Eigen::Isometry3d error = edge.measured.inverse() * from.inverse() * to;
  const Eigen::AngleAxisd rotation(error.linear());
  Vector6d e;
  e << rotation.angle() * rotation.axis(), error.translation();
  return e;
}

Matrix6d Adjoint(const Eigen::Isometry3d& pose) {
  Matrix6d adjoint = Matrix6d::Zero();
  const Eigen::Matrix3d r = pose.linear();
  adjoint.block<3, 3>(0, 0) = r;
  adjoint.block<3, 3>(3, 0) = SkewSymmetric(pose.translation()) * r;
  adjoint.block<3, 3>(3, 3) = r;
  return adjoint;
}

PoseGraphResult OptimizePoseGraph(std::vector<Eigen::Isometry3d> poses, const std::vector<PoseGraphEdge>& edges,
                                  const PoseGraphSettings& settings) {
  for (const PoseGraphEdge& edge : edges) {
    if (edge.from >= poses.size() || edge.to >= poses.size() || edge.from == edge.to) {
      throw std::invalid_argument("OptimizePoseGraph: an edge names a missing pose or joins a pose to itself");
    }
  }
  PoseGraphResult result;
  result.initial_cost = Cost(poses, edges);
  const std::size_t free_poses = poses.empty() ? 0 : poses.size() - 1;
  // Pose k (k ≥ 1) owns columns 6(k−1) … 6(k−1)+5; a few dozen scans make a dense system of a few hundred unknowns.
  const auto column = [](std::size_t pose) { return static_cast<Eigen::Index>(6 * (pose - 1)); };
  for (int iteration = 0; iteration < settings.max_iterations && free_poses > 0; ++iteration) {
    Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(6 * free_poses, 6 * free_poses);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(6 * free_poses);
    for (const PoseGraphEdge& edge : edges) {
      const Vector6d e = EdgeResidual(edge, poses[edge.from], poses[edge.to]);
      // measured⁻¹ · T_from⁻¹ · ExpUpdate(−δ_from) · ExpUpdate(δ_to) · T_to ≈ ExpUpdate(A·(δ_to − δ_from)) · error,
      // with A = Ad(measured⁻¹ · T_from⁻¹); to first order the residual moves by A·(δ_to − δ_from).
      const Matrix6d a = Adjoint(edge.measured.inverse() * poses[edge.from].inverse());
      const Matrix6d weighted = a.transpose() * edge.information;
      const Matrix6d block = weighted * a;
      const Vector6d g = weighted * e;
      if (edge.to != 0) {
        hessian.block<6, 6>(column(edge.to), column(edge.to)) += block;
        gradient.segment<6>(column(edge.to)) += g;
      }
      if (edge.from != 0) {
        hessian.block<6, 6>(column(edge.from), column(edge.from)) += block;
        gradient.segment<6>(column(edge.from)) -= g;
      }
      if (edge.to != 0 && edge.from != 0) {
        hessian.block<6, 6>(column(edge.to), column(edge.from)) -= block;
        hessian.block<6, 6>(column(edge.from), column(edge.to)) -= block;
      }
    }
    // A pose no edge reaches keeps its place instead of making the system singular.
    for (Eigen::Index i = 0; i < hessian.rows(); ++i) {
      if (hessian(i, i) == 0.0) hessian(i, i) = 1.0;
    }
    const Eigen::VectorXd delta = hessian.ldlt().solve(-gradient);
    if (!delta.allFinite()) break;
    ++result.iterations;
    double largest_rotation = 0.0, largest_translation = 0.0;
    for (std::size_t k = 1; k < poses.size(); ++k) {
      const Vector6d step = delta.segment<6>(column(k));
      poses[k] = ExpUpdate(step) * poses[k];
      largest_rotation = std::max(largest_rotation, step.head<3>().norm());
      largest_translation = std::max(largest_translation, step.tail<3>().norm());
    }
    if (largest_rotation < settings.converged_rotation_rad && largest_translation < settings.converged_translation_m) {
      break;
    }
  }
  result.final_cost = Cost(poses, edges);
  result.poses = std::move(poses);
  return result;
}

}  // namespace vantage::registration
