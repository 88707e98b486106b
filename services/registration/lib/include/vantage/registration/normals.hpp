#pragma once

#include <vector>

#include <Eigen/Core>

#include "vantage/geometry/kdtree.hpp"

namespace vantage::registration {

struct NormalSettings {
  int neighbours = 10;
  // A neighbourhood whose smallest PCA eigenvalue is above this share of the total is not a surface (a corner, a
  // cluster of noise): its normal is left zero and ICP skips it.
  double max_curvature = 0.15;
  // A neighbourhood spread along a line (one lidar ring, a cable) has no defined normal: its middle eigenvalue must
  // be at least this share of the largest.
  double min_middle_to_largest = 0.05;
};

// Surface normals by PCA of each point's k nearest neighbours (unit length, or zero where there is no surface).
// Parallel over points; `tree` must index `points`.
std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& points, const PointKdTree& tree,
                                             const NormalSettings& settings = {});

// Flips each normal to point toward the scanner that saw its point, so it tells which side of a surface was seen.
void OrientTowardViewpoint(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint,
                           std::vector<Eigen::Vector3d>& normals);

// Whether a scanner at `viewpoint` sees the front of the surface through `point` whose oriented normal is `normal`.
// The two faces of a thin wall are a few centimetres apart but face opposite ways: a scan from one room must not match
// the face seen from the other.
inline bool SeesFrontSide(const Eigen::Vector3d& normal, const Eigen::Vector3d& point,
                          const Eigen::Vector3d& viewpoint) {
  return normal.dot(viewpoint - point) > 0.0;
}

}  // namespace vantage::registration
