// The only translation unit of the library that includes PCL (its registration templates compile slowly).
#include "vantage/registration/ndt.hpp"

#include <cmath>
#include <exception>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/ndt.h>
#include <spdlog/spdlog.h>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"

namespace vantage::registration {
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

}  // namespace

NdtResult AlignNdt(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                   const Eigen::Isometry3d& initial, const NdtSettings& settings) {
  NdtResult result;
  result.pose = initial;
  if (source.empty() || target.empty() || settings.resolutions_m.empty()) return result;
  const auto sample = [](const std::vector<Eigen::Vector3d>& points, double voxel_m) {
    PointCloud cloud;
    cloud.points = points;
    return voxel_m > 0.0 ? VoxelDownsample(cloud, voxel_m) : cloud;
  };
  const PointCloud sampled = sample(source, settings.source_voxel_m);

  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;
  // PCL's thresholds are the squared translation and the cosine of the angle of one step.
  ndt.setTransformationEpsilon(settings.converged_translation_m * settings.converged_translation_m);
  ndt.setTransformationRotationEpsilon(std::cos(settings.converged_rotation_rad));
  ndt.setStepSize(settings.step_size_m);
  ndt.setMaximumIterations(settings.max_iterations);
  ndt.setInputTarget(ToPcl(sample(target, settings.target_voxel_m).points));
  ndt.setInputSource(ToPcl(sampled.points));
  Cloud aligned;
  try {
    for (const double resolution_m : settings.resolutions_m) {
      ndt.setResolution(static_cast<float>(resolution_m));
      ndt.align(aligned, result.pose.matrix().cast<float>());
      if (!ndt.hasConverged()) break;
      result.pose.matrix() = ndt.getFinalTransformation().cast<double>();
      // Single-precision products leave the rotation a few 1e-7 off orthonormal.
      result.pose.linear() = Eigen::Quaterniond(result.pose.linear()).normalized().toRotationMatrix();
      result.iterations += ndt.getFinalNumIteration();
      result.ok = true;
    }
  } catch (const std::exception& error) {
    // PCL throws on inputs it cannot use (too few points per cell); the caller reports the scan as failed.
    spdlog::warn("event=ndt_failed error=\"{}\"", error.what());
    result.ok = false;
  }
  return result;
}

}  // namespace vantage::registration
