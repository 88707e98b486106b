#include "vantage/thermal_model/normal_estimation.hpp"

#include <Eigen/Eigenvalues>
#include <tbb/parallel_for.h>

namespace vantage::thermal_model {

void EstimateNormals(VoxelMap& map, const std::vector<std::uint64_t>& keys, double radius_m) {
  const double voxel_m = map.voxel_m();
  const std::vector<Eigen::Vector3i> offsets = SphereOffsets(radius_m / voxel_m);
  tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
    Voxel* voxel = map.Find(keys[i]);
    if (voxel == nullptr) return;
    VoxelAttributes& attributes = voxel->attributes;
    attributes.has_normal = false;
    attributes.curvature = 1.0;
    if (!attributes.kept) return;
    PointSums sums;
    sums.origin = VoxelCorner(voxel->key, voxel_m);
    sums.Add(*voxel, voxel_m);
    int neighbours = 0;
    for (const Eigen::Vector3i& offset : offsets) {
      const Voxel* neighbour = map.Find(NeighbourKey(voxel->key, offset.x(), offset.y(), offset.z()));
      if (neighbour == nullptr || !neighbour->attributes.kept) continue;
      if (neighbour->attributes.view.dot(attributes.view) <= 0.0) continue;
      sums.Add(*neighbour, voxel_m);
      ++neighbours;
    }
    if (neighbours < 5) return;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(sums.Covariance());
    const Eigen::Vector3d eigenvalues = solver.eigenvalues().cwiseMax(0.0);
    const double total = eigenvalues.sum();
    if (!(total > 0.0)) return;
    Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
    if (normal.dot(attributes.view) < 0.0) normal = -normal;
    attributes.normal = normal;
    attributes.curvature = eigenvalues[0] / total;
    attributes.has_normal = true;
  });
}

}  // namespace vantage::thermal_model
