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
  tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
    Voxel* voxel = map.Find(keys[i]);
    if (voxel == nullptr) return;
    VoxelAttributes& attributes = voxel->attributes;
    attributes.has_normal = false;
    attributes.curvature = 1.0;
    if (!attributes.kept) return;
    std::vector<const Voxel*> neighbourhood{voxel};
    for (const Eigen::Vector3i& offset : offsets) {
      const Voxel* neighbour = map.Find(NeighbourKey(voxel->key, offset.x(), offset.y(), offset.z()));
      if (neighbour == nullptr || !neighbour->attributes.kept) continue;
      if (neighbour->attributes.view.dot(attributes.view) <= 0.0) continue;
      neighbourhood.push_back(neighbour);
    }
    if (neighbourhood.size() < 6) return;
    const auto fit = [&](const Eigen::Vector3d* normal, double offset) {
      PointSums sums;
      sums.origin = VoxelCorner(voxel->key, voxel_m);
      for (const Voxel* neighbour : neighbourhood) {
        if (normal == nullptr || std::abs(normal->dot(neighbour->attributes.centroid) - offset) <= trim_m) {
          sums.Add(*neighbour, voxel_m);
        }
      }
      return sums;
    };
    // The plain PCA first, then again on the voxels near its plane: near an edge the other surface's voxels fall
    // away and the normal is the voxel's own surface's until the voxel itself straddles the edge.
    const PointSums all = fit(nullptr, 0.0);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(all.Covariance());
    const Eigen::Vector3d first_normal = solver.eigenvectors().col(0).normalized();
    const PointSums near = fit(&first_normal, first_normal.dot(all.Mean()));
    if (near.count < 3.0) return;
    solver.computeDirect(near.Covariance());
    const Eigen::Vector3d eigenvalues = solver.eigenvalues().cwiseMax(0.0);
    const double total = eigenvalues.sum();
    if (!(total > 0.0)) return;
    Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
    if (normal.dot(attributes.view) < 0.0) normal = -normal;
    attributes.normal = normal;
    // The curvature of the whole neighbourhood: it is what tells a voxel at an edge from one inside a surface.
    const Eigen::Vector3d all_eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(all.Covariance(), Eigen::EigenvaluesOnly)
            .eigenvalues()
            .cwiseMax(0.0);
    attributes.curvature = all_eigenvalues[0] / std::max(all_eigenvalues.sum(), 1e-300);
    attributes.has_normal = true;
  });
}

}  // namespace vantage::thermal_model
