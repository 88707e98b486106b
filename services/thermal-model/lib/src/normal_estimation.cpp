#include "vantage/thermal_model/normal_estimation.hpp"

#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>
#include <Eigen/Eigenvalues>

namespace vantage::thermal_model {

void EstimateNormals(VoxelMap& map, const std::vector<std::uint64_t>& keys, double radius_m) {
  const double voxel_m = map.voxel_m();
  const std::vector<Eigen::Vector3i> offsets = SphereOffsets(radius_m / voxel_m);
  const double trim_m = 0.4 * voxel_m;
  constexpr double kSimilarViewCos = 0.5;
  tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
    Voxel* voxel = map.Find(keys[i]);
    if (voxel == nullptr) return;
    VoxelAttributes& attributes = voxel->attributes;
    attributes.has_normal = false;
    attributes.curvature = 1.0;
    if (!attributes.kept) return;
    // Candidates: kept voxels within the radius seen from about the same direction (a scanner's rays to a patch of
    // 15 cm are nearly parallel; the far face of a partition wall is seen from the other way).
    std::vector<const Voxel*> candidates;
    std::vector<const Voxel*> similar_view{voxel};
    for (const Eigen::Vector3i& offset : offsets) {
      const Voxel* neighbour = map.Find(NeighbourKey(voxel->key, offset.x(), offset.y(), offset.z()));
      if (neighbour == nullptr || !neighbour->attributes.kept) continue;
      candidates.push_back(neighbour);
      if (neighbour->attributes.view.dot(attributes.view) > kSimilarViewCos) similar_view.push_back(neighbour);
    }
    if (similar_view.size() < 6) return;
    const auto sums_of = [&](const std::vector<const Voxel*>& voxels) {
      PointSums sums;
      sums.origin = VoxelCorner(voxel->key, voxel_m);
      for (const Voxel* v : voxels) sums.Add(*v, voxel_m);
      return sums;
    };
    // The PCA of the similarly seen neighbours first: its curvature tells a voxel at an edge from one inside a
    // surface. Then again on every candidate on the same side of that plane and near it through the voxel's own
    // centroid: near an edge the other surface falls away and the normal is the voxel's own surface's, and a face
    // seen by several scanners from wide apart gets all of them.
    const PointSums first = sums_of(similar_view);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(first.Covariance());
    const Eigen::Vector3d first_eigenvalues = solver.eigenvalues().cwiseMax(0.0);
    if (!(first_eigenvalues.sum() > 0.0)) return;
    Eigen::Vector3d first_normal = solver.eigenvectors().col(0).normalized();
    if (first_normal.dot(attributes.view) < 0.0) first_normal = -first_normal;
    const double offset = first_normal.dot(attributes.centroid);
    std::vector<const Voxel*> near{voxel};
    for (const Voxel* v : candidates) {
      if (v->attributes.view.dot(first_normal) > 0.0 &&
          std::abs(first_normal.dot(v->attributes.centroid) - offset) <= trim_m) {
        near.push_back(v);
      }
    }
    if (near.size() < 6) return;
    solver.computeDirect(sums_of(near).Covariance());
    Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
    if (normal.dot(attributes.view) < 0.0) normal = -normal;
    attributes.normal = normal;
    attributes.curvature = first_eigenvalues[0] / first_eigenvalues.sum();
    attributes.has_normal = true;
  });
}

}  // namespace vantage::thermal_model
