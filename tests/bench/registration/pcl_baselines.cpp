#include "pcl_baselines.hpp"

#include <chrono>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/ndt.h>

namespace vantage::bench {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr ToPcl(const std::vector<Eigen::Vector3d>& points) {
  auto cloud = pcl::make_shared<Cloud>();
  cloud->reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  }
  return cloud;
}

// PCL keeps the iteration count protected; these expose it.
struct Icp : pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
  int iterations() const { return nr_iterations_; }
};
struct Gicp : pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
  int iterations() const { return nr_iterations_; }
};

// Vantage's convergence thresholds (1e-5 m, 1e-6 rad), in PCL's terms (squared translation, cosine of the angle).
template <class Registration>
void SetConvergence(Registration& registration) {
  registration.setTransformationEpsilon(1e-10);
  registration.setTransformationRotationEpsilon(1.0 - 5e-13);
}

template <class Registration, class Iterations, class Configure>
BaselineResult RunStages(Registration& registration, const std::vector<Eigen::Vector3d>& target,
                         const std::vector<BaselineStage>& stages, const Eigen::Isometry3d& initial,
                         Iterations iterations_of, Configure configure) {
  const auto start = std::chrono::steady_clock::now();
  BaselineResult result;
  result.pose = initial;
  registration.setInputTarget(ToPcl(target));
  Cloud aligned;
  for (const BaselineStage& stage : stages) {
    registration.setInputSource(ToPcl(stage.source));
    configure(registration, stage);
    registration.setMaximumIterations(stage.iterations);
    registration.align(aligned, result.pose.matrix().cast<float>());
    result.pose.matrix() = registration.getFinalTransformation().template cast<double>();
    result.iterations += iterations_of(registration);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

BaselineResult PclIcp(const std::vector<Eigen::Vector3d>& target, const std::vector<BaselineStage>& stages,
                      const Eigen::Isometry3d& initial) {
  Icp icp;
  SetConvergence(icp);
  return RunStages(
      icp, target, stages, initial, [](const Icp& r) { return r.iterations(); },
      [](Icp& r, const BaselineStage& stage) { r.setMaxCorrespondenceDistance(stage.radius_m); });
}

BaselineResult PclGicp(const std::vector<Eigen::Vector3d>& target, const std::vector<BaselineStage>& stages,
                       const Eigen::Isometry3d& initial) {
  Gicp gicp;
  SetConvergence(gicp);
  return RunStages(
      gicp, target, stages, initial, [](const Gicp& r) { return r.iterations(); },
      [](Gicp& r, const BaselineStage& stage) { r.setMaxCorrespondenceDistance(stage.radius_m); });
}

BaselineResult PclNdt(const std::vector<Eigen::Vector3d>& target, const std::vector<BaselineStage>& stages,
                      const Eigen::Isometry3d& initial) {
  using Ndt = pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ>;
  Ndt ndt;
  ndt.setTransformationEpsilon(1e-5);
  ndt.setStepSize(0.1);
  return RunStages(
      ndt, target, stages, initial, [](const Ndt& r) { return r.getFinalNumIteration(); },
      [](Ndt& r, const BaselineStage& stage) { r.setResolution(static_cast<float>(stage.radius_m)); });
}

}  // namespace vantage::bench
