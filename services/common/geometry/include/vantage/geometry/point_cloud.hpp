#pragma once

#include <vector>

#include <Eigen/Core>

namespace vantage {

// Plain point data, in the frame its owner states (scanner frame for a raw scan, mission frame once registered).
struct PointCloud {
  std::vector<Eigen::Vector3d> points;
  std::vector<float> intensities;  // empty, or one per point

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_intensity() const { return !intensities.empty(); }
};

}  // namespace vantage
