#include "vantage/thermal_model/statistical_outlier_removal.hpp"

#include <algorithm>
#include <array>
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

void RemoveStatisticalOutliers(const VoxelNeighbourhoods& neighbourhoods, double voxel_m,
                               const OutlierSettings& settings) {
  const auto k = static_cast<std::size_t>(std::max(1, settings.neighbours));
  const double missing_m = (settings.search_rings + 0.5) * voxel_m;
  const double max_squared_rings = settings.search_rings * settings.search_rings + 1e-9;
  const auto within = [&](std::size_t i, std::size_t j) {
    return neighbourhoods.squared_rings(i, j) <= max_squared_rings;
  };
  const std::size_t n = neighbourhoods.size();

  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    Voxel* voxel = neighbourhoods.voxel(i);
    if (voxel == nullptr) return;
    std::array<double, 64> distances;
    std::size_t found = 0;
    for (std::size_t j = 0; j < neighbourhoods.count(i) && within(i, j) && found < distances.size(); ++j) {
      distances[found++] = (neighbourhoods.neighbour(i, j)->attributes.centroid - voxel->attributes.centroid).norm();
    }
    const std::size_t used = std::min(k, distances.size());
    for (std::size_t j = found; j < used; ++j) distances[j] = missing_m;
    const std::size_t filled = std::max(found, used);
    std::partial_sort(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(used),
                      distances.begin() + static_cast<std::ptrdiff_t>(filled));
    double sum = 0.0;
    for (std::size_t j = 0; j < used; ++j) sum += distances[j];
    voxel->attributes.mean_neighbour_distance_m = sum / static_cast<double>(used);
  });

  // A floor under the spread keeps the corners of a regular voxel grid, whose distances differ by a fraction of a
  // voxel from their neighbours' without being outliers.
  const double spread_floor_m = 0.25 * voxel_m;
  std::vector<char> verdict(n, 0);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    const Voxel* voxel = neighbourhoods.voxel(i);
    if (voxel == nullptr) return;
    std::size_t found = 0;
    double weight = static_cast<double>(voxel->sums.count);
    double sum = weight * voxel->attributes.mean_neighbour_distance_m;
    double sum_squares = sum * voxel->attributes.mean_neighbour_distance_m;
    for (std::size_t j = 0; j < neighbourhoods.count(i) && within(i, j); ++j) {
      const Voxel* neighbour = neighbourhoods.neighbour(i, j);
      const double w = static_cast<double>(neighbour->sums.count);
      const double d = neighbour->attributes.mean_neighbour_distance_m;
      weight += w;
      sum += w * d;
      sum_squares += w * d * d;
      ++found;
    }
    if (2 * found < k) return;
    const double mean = sum / weight;
    const double spread = std::sqrt(std::max(0.0, sum_squares / weight - mean * mean));
    verdict[i] =
        voxel->attributes.mean_neighbour_distance_m <= mean + settings.stddev * std::max(spread, spread_floor_m);
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (Voxel* voxel = neighbourhoods.voxel(i)) voxel->attributes.kept = verdict[i] != 0;
  }
}

}  // namespace vantage::thermal_model
