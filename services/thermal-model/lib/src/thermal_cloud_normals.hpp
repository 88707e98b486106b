#pragma once

#include <vector>

#include <Eigen/Core>

namespace vantage::thermal_model {

// A normal per point for the viewing angle only (a coarse one does): the PCA of the points in the point's cube of
// side voxel_m, facing the scanner at the origin; zero where a cube holds fewer than five points or no surface.
std::vector<Eigen::Vector3f> CoarseNormals(const std::vector<Eigen::Vector3d>& points_scanner, double voxel_m);

}  // namespace vantage::thermal_model
