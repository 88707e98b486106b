#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vantage::registration {

// The wall-climbing paper registers raw points by the Normal Distributions Transform (PCL's), seeded by the IMU:
// Gaussians per voxel take the local surface into account where point features are ill-constrained.
struct NdtSettings {
  // Voxel resolutions, coarse to fine, each stage seeded by the previous. A cell must hold a few points of a surface
  // to give it a Gaussian; 1 m then 0.5 m fits a room-sized space.
  std::vector<double> resolutions_m = {1.0, 0.5};
  int max_iterations = 35;   // per resolution
  double step_size_m = 0.1;  // More–Thuente line search's largest step
  // A resolution ends when one step moves less than both of these.
  double converged_translation_m = 1e-4;
  double converged_rotation_rad = 1e-5;
  // The source as NDT sees it (the target is the map crop as given): PCL's NDT runs on one core, and 10 cm keeps it
  // to a few thousand points of a room; the ICP refinement after it uses the full sampling.
  double source_voxel_m = 0.10;
  double target_voxel_m = 0.05;  // a cell of 0.5 m still holds hundreds of points of each surface through it
};

struct NdtResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // maps source points into the target frame
  int iterations = 0;
  bool ok = false;  // false when PCL could not run (too few points, no target cells)
};

// `source` in its scanner frame, `target` in the mission frame (both sampled down here as the settings say). PCL
// computes in single precision, which in the mission frame of a building (tens of metres) keeps a few micrometres:
// below what NDT resolves anyway.
NdtResult AlignNdt(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                   const Eigen::Isometry3d& initial, const NdtSettings& settings = {});

}  // namespace vantage::registration
