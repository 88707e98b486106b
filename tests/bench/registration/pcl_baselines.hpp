#pragma once

// PCL's registrations as baselines for the benchmark, behind plain types so only pcl_baselines.cpp includes PCL
// (its registration headers take tens of seconds to compile).

#include <vector>

#include <Eigen/Geometry>

namespace vantage::bench {

struct BaselineStage {
  double radius_m;  // max correspondence distance (ICP, GICP) or voxel resolution (NDT)
  int iterations;
  std::vector<Eigen::Vector3d> source;  // scanner frame, this stage's sampling
};

struct BaselineResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int iterations = 0;
  double seconds = 0.0;
};

// Each stage seeded by the previous; the target (mission frame) is indexed once for all stages.
BaselineResult PclIcp(const std::vector<Eigen::Vector3d>& target, const std::vector<BaselineStage>& stages,
                      const Eigen::Isometry3d& initial);
BaselineResult PclGicp(const std::vector<Eigen::Vector3d>& target, const std::vector<BaselineStage>& stages,
                       const Eigen::Isometry3d& initial);
BaselineResult PclNdt(const std::vector<Eigen::Vector3d>& target, const std::vector<BaselineStage>& stages,
                      const Eigen::Isometry3d& initial);

}  // namespace vantage::bench
