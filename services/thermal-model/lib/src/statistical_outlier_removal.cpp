#include "vantage/thermal_model/statistical_outlier_removal.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

namespace vantage::thermal_model {

void RefreshCentroids(VoxelMap& map, const std::vector<std::uint64_t>& keys) {
  const double voxel_m = map.voxel_m();
  tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
    Voxel* voxel = map.Find(keys[i]);
    if (voxel == nullptr) return;
    voxel->attributes.centroid = Centroid(*voxel, voxel_m);
    voxel->attributes.view = MeanView(voxel->sums);
  });
}

void RemoveStatisticalOutliers(VoxelMap& map, const std::vector<std::uint64_t>& keys, const OutlierSettings& settings) {
  const std::vector<Eigen::Vector3i> offsets = SphereOffsets(settings.search_rings);
  const auto k = static_cast<std::size_t>(std::max(1, settings.neighbours));
  const double missing_m = (settings.search_rings + 0.5) * map.voxel_m();

  tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
    Voxel* voxel = map.Find(keys[i]);
    if (voxel == nullptr) return;
    std::vector<double> distances;
    distances.reserve(offsets.size());
    for (const Eigen::Vector3i& offset : offsets) {
      const Voxel* neighbour = map.Find(NeighbourKey(voxel->key, offset.x(), offset.y(), offset.z()));
      if (neighbour != nullptr) {
        distances.push_back((neighbour->attributes.centroid - voxel->attributes.centroid).norm());
      }
    }
    const std::size_t found = distances.size();
    distances.resize(std::max(found, k), missing_m);
    std::partial_sort(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k), distances.end());
    double sum = 0.0;
    for (std::size_t j = 0; j < k; ++j) sum += distances[j];
    voxel->attributes.mean_neighbour_distance_m = sum / static_cast<double>(k);
    // Borrow `kept` as "enough neighbours" until the verdict pass.
    voxel->attributes.kept = 2 * found >= k;
  });

  // A floor under the spread keeps the corners of a regular voxel grid, whose distances differ by a fraction of a
  // voxel from their neighbours' without being outliers.
  const double spread_floor_m = 0.25 * map.voxel_m();
  std::vector<char> verdict(keys.size(), 0);
  tbb::parallel_for(std::size_t{0}, keys.size(), [&](std::size_t i) {
    const Voxel* voxel = map.Find(keys[i]);
    if (voxel == nullptr || !voxel->attributes.kept) return;
    double weight = static_cast<double>(voxel->sums.count);
    double sum = weight * voxel->attributes.mean_neighbour_distance_m;
    double sum_squares = sum * voxel->attributes.mean_neighbour_distance_m;
    for (const Eigen::Vector3i& offset : offsets) {
      const Voxel* neighbour = map.Find(NeighbourKey(voxel->key, offset.x(), offset.y(), offset.z()));
      if (neighbour == nullptr) continue;
      const double w = static_cast<double>(neighbour->sums.count);
      const double d = neighbour->attributes.mean_neighbour_distance_m;
      weight += w;
      sum += w * d;
      sum_squares += w * d * d;
    }
    const double mean = sum / weight;
    const double spread = std::sqrt(std::max(0.0, sum_squares / weight - mean * mean));
    verdict[i] =
        voxel->attributes.mean_neighbour_distance_m <= mean + settings.stddev * std::max(spread, spread_floor_m);
  });
  for (std::size_t i = 0; i < keys.size(); ++i) {
    Voxel* voxel = map.Find(keys[i]);
    if (voxel != nullptr) voxel->attributes.kept = verdict[i] != 0;
  }
}

}  // namespace vantage::thermal_model
