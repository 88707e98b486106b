#include "vantage/thermal_model/normal_estimation.hpp"

#include <cmath>

#include <tbb/parallel_for.h>
#include <Eigen/Eigenvalues>

namespace vantage::thermal_model {
namespace {

// Weighted moments of voxel centroids about a voxel's own centroid (small numbers: no cancellation).
struct CentroidMoments {
  double weight = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();

  void Add(const Voxel& voxel, const Eigen::Vector3d& origin) {
    const double w = static_cast<double>(voxel.sums.count);
    const Eigen::Vector3d d = voxel.attributes.centroid - origin;
    weight += w;
    sum += w * d;
    outer.noalias() += (w * d) * d.transpose();
  }
  Eigen::Matrix3d Covariance() const {
    const Eigen::Vector3d mean = sum / weight;
    return outer / weight - mean * mean.transpose();
  }
};

}  // namespace

void EstimateNormals(const VoxelNeighbourhoods& neighbourhoods, double voxel_m, double radius_m) {
  const double max_squared_rings = (radius_m / voxel_m) * (radius_m / voxel_m) + 1e-9;
  const double trim_m = 0.4 * voxel_m;
  constexpr double kSimilarViewCos = 0.5;
  constexpr int kMinNeighbours = 5;
  tbb::parallel_for(std::size_t{0}, neighbourhoods.size(), [&](std::size_t i) {
    Voxel* voxel = neighbourhoods.voxel(i);
    if (voxel == nullptr) return;
    VoxelAttributes& attributes = voxel->attributes;
    attributes.has_normal = false;
    attributes.curvature = 1.0;
    if (!attributes.kept) return;
    const Eigen::Vector3d& origin = attributes.centroid;
    // The PCA of the kept neighbours seen from within 60° of the voxel's own viewing direction first (a scanner's rays
    // to a patch of a normal radius are nearly parallel; the far face of a partition wall is seen the other way): its
    // curvature tells a voxel at an edge from one inside a surface.
    CentroidMoments first;
    first.Add(*voxel, origin);
    int similar = 0;
    for (std::size_t j = 0; j < neighbourhoods.count(i) && neighbourhoods.squared_rings(i, j) <= max_squared_rings;
         ++j) {
      const Voxel& neighbour = *neighbourhoods.neighbour(i, j);
      if (!neighbour.attributes.kept || neighbour.attributes.view.dot(attributes.view) <= kSimilarViewCos) continue;
      first.Add(neighbour, origin);
      ++similar;
    }
    if (similar < kMinNeighbours) return;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(first.Covariance());
    const Eigen::Vector3d first_eigenvalues = solver.eigenvalues().cwiseMax(0.0);
    if (!(first_eigenvalues.sum() > 0.0)) return;
    Eigen::Vector3d first_normal = solver.eigenvectors().col(0).normalized();
    if (first_normal.dot(attributes.view) < 0.0) first_normal = -first_normal;
    // Then every kept neighbour on that plane's seen side and near it through the voxel: near an edge the other
    // surface falls away and the normal is the voxel's own surface's, and a face seen by scanners wide apart gets
    // all of them.
    CentroidMoments near;
    near.Add(*voxel, origin);
    int on_plane = 0;
    for (std::size_t j = 0; j < neighbourhoods.count(i) && neighbourhoods.squared_rings(i, j) <= max_squared_rings;
         ++j) {
      const Voxel& neighbour = *neighbourhoods.neighbour(i, j);
      if (!neighbour.attributes.kept || neighbour.attributes.view.dot(first_normal) <= 0.0) continue;
      if (std::abs(first_normal.dot(neighbour.attributes.centroid - origin)) > trim_m) continue;
      near.Add(neighbour, origin);
      ++on_plane;
    }
    if (on_plane < kMinNeighbours) return;
    solver.computeDirect(near.Covariance());
    Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
    if (normal.dot(attributes.view) < 0.0) normal = -normal;
    attributes.normal = normal;
    attributes.curvature = first_eigenvalues[0] / first_eigenvalues.sum();
    attributes.has_normal = true;
  });
}

}  // namespace vantage::thermal_model
