// Pose-graph Gauss–Newton against ground truth: noisy relative measurements around a loop of poses.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "vantage/geometry/pose.hpp"
#include "vantage/registration/pose_graph.hpp"

namespace vantage::registration {
namespace {

Eigen::Isometry3d Noisy(const Eigen::Isometry3d& pose, double sigma_m, double sigma_rad, std::mt19937_64& random) {
  std::normal_distribution<double> t(0.0, sigma_m), r(0.0, sigma_rad);
  const Eigen::Vector3d rotation(r(random), r(random), r(random));
  Eigen::Isometry3d noise = Eigen::Isometry3d::Identity();
  noise.linear() = Eigen::AngleAxisd(rotation.norm(), rotation.normalized()).toRotationMatrix();
  noise.translation() = Eigen::Vector3d(t(random), t(random), t(random));
  return pose * noise;
}

// Twelve poses on a circle, each measured against its two predecessors and the loop closed.
struct Loop {
  std::vector<Eigen::Isometry3d> truth, start;
  std::vector<PoseGraphEdge> edges;
};

Loop MakeLoop(double sigma_m, double sigma_rad, std::uint64_t seed) {
  Loop loop;
  std::mt19937_64 random(seed);
  const int n = 12;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * k / n;
    loop.truth.push_back(PlanarPose(5.0 * std::cos(a), 5.0 * std::sin(a), a + M_PI / 2, 1.4 + 0.1 * std::sin(3 * a)));
  }
  Matrix6d information = Matrix6d::Identity();
  information.topLeftCorner<3, 3>() /= sigma_rad * sigma_rad;
  information.bottomRightCorner<3, 3>() /= sigma_m * sigma_m;
  const auto add = [&](int from, int to) {
    const Eigen::Isometry3d relative = loop.truth[from].inverse() * loop.truth[to];
    loop.edges.push_back({static_cast<std::size_t>(from), static_cast<std::size_t>(to),
                          Noisy(relative, sigma_m, sigma_rad, random), information});
  };
  for (int k = 1; k < n; ++k) {
    add(k - 1, k);
    if (k >= 2) add(k - 2, k);
  }
  add(n - 1, 0);
  add(n - 2, 0);
  // The start chains the consecutive measurements, as sequential registration would: its error grows around the loop.
  loop.start.push_back(loop.truth[0]);
  for (int k = 1; k < n; ++k) loop.start.push_back(loop.start.back() * loop.edges[k == 1 ? 0 : 2 * k - 3].measured);
  return loop;
}

double LargestError(const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Isometry3d>& truth) {
  double largest = 0.0;
  for (std::size_t k = 0; k < poses.size(); ++k) largest = std::max(largest, TranslationDistance(poses[k], truth[k]));
  return largest;
}

TEST(PoseGraph, ExactMeasurementsRecoverTheTruthFromADriftedStart) {
  Loop loop = MakeLoop(1e-9, 1e-9, 1);
  std::mt19937_64 random(2);
  for (std::size_t k = 1; k < loop.start.size(); ++k) loop.start[k] = Noisy(loop.truth[k], 0.2, 0.05, random);
  const PoseGraphResult result = OptimizePoseGraph(loop.start, loop.edges);
  EXPECT_LE(LargestError(result.poses, loop.truth), 1e-6);
  for (std::size_t k = 0; k < loop.truth.size(); ++k) EXPECT_LE(RotationAngleDeg(result.poses[k], loop.truth[k]), 1e-5);
  EXPECT_LT(result.final_cost, 1e-6 * result.initial_cost);
  EXPECT_TRUE(result.poses[0].isApprox(loop.truth[0]));  // the gauge stays put
}

TEST(PoseGraph, LoopClosureSpreadsTheDriftOfNoisyMeasurements) {
  const Loop loop = MakeLoop(0.002, 0.0005, 3);
  const double chained = LargestError(loop.start, loop.truth);
  const PoseGraphResult result = OptimizePoseGraph(loop.start, loop.edges);
  const double refined = LargestError(result.poses, loop.truth);
  std::printf("pose graph: chained %.2f mm, refined %.2f mm, %d iterations\n", chained * 1000, refined * 1000,
              result.iterations);
  EXPECT_LT(refined, 0.6 * chained);
  EXPECT_LT(result.final_cost, result.initial_cost);
}

TEST(PoseGraph, AdjointMovesATwistIntoAnotherFrame) {
  const Eigen::Isometry3d pose = PlanarPose(1.0, -2.0, 0.7, 0.5);
  Vector6d twist;
  twist << 0.01, -0.02, 0.03, 0.1, 0.2, -0.3;
  const auto expd = [](const Vector6d& x) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::AngleAxisd(x.head<3>().norm(), x.head<3>().normalized()).toRotationMatrix();
    t.translation() = x.tail<3>();
    return t;
  };
  // First order: Exp(Ad·ξ·ε) ≈ T·Exp(ξ·ε)·T⁻¹ for small ε.
  const double e = 1e-6;
  const Eigen::Isometry3d left = expd(Adjoint(pose) * twist * e);
  const Eigen::Isometry3d right = pose * expd(twist * e) * pose.inverse();
  EXPECT_LE((left.matrix() - right.matrix()).norm(), 1e-10);
}

}  // namespace
}  // namespace vantage::registration
