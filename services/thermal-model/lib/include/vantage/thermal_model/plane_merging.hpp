#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vantage/thermal_model/ransac_plane.hpp"

namespace vantage::thermal_model {

// One grown region with its plane: what merging and the polygons work on.
struct PlaneRegion {
  std::uint64_t id = 0;                // its first voxel key: the same region always has the same id
  std::vector<std::uint64_t> voxels;   // the grown region (ascending)
  std::vector<std::uint64_t> inliers;  // RANSAC's inliers among them (ascending)
  std::vector<std::uint64_t> support;  // inliers and the plane's support beyond them (plane_support.hpp)
  std::vector<Eigen::Vector3d> support_centroids;
  PlaneFit fit;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();  // the support centroids' bounding box
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
};

struct MergeSettings {
  double angle_deg = 2.0;
  double offset_m = 0.04;
  double gap_m = 0.15;
};

// Coplanar: normals within angle_deg and on the same side (a partition wall's two faces never are), and each
// region's centroid within offset_m of the other's plane (two parallel walls 10 cm apart never are).
bool Coplanar(const PlaneRegion& a, const PlaneRegion& b, const MergeSettings& settings);
// The two regions' support voxels come within gap_m of each other in the plane (their projections touch or
// overlap), measured on a raster of gap_m / 2 cells in the frame of the region with the smaller id.
bool Touching(const PlaneRegion& a, const PlaneRegion& b, const MergeSettings& settings);

// Groups of regions to merge into one plane (wall-climbing paper III.B's regions of one surface): the connected
// components of "coplanar and touching", so the same wall seen from two rooms' scans, or split by a column's normal
// bend or a pipe in front of it, is one plane. Coplanar regions joined by nothing stay apart: one plane is one
// connected polygon (plane.hpp). Each group's indexes ascending, groups by their first index.
std::vector<std::vector<std::size_t>> MergeGroups(const std::vector<const PlaneRegion*>& regions,
                                                  const MergeSettings& settings);

}  // namespace vantage::thermal_model
