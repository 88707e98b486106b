#pragma once

#include "vantage/geometry/point_cloud.hpp"

namespace vantage::registration {

// BIMBot 3.2.3 range and noise filtering, applied to every scan in its scanner frame before anything else.
struct PreprocessSettings {
  double min_range_m = 0.6;  // the scanner's near limit; closer returns hit the robot itself
  double max_range_m = 70.0;
  // 2 cm: the finest ICP stage and the combined map sample at 2 cm, so finer voxels here only cost time.
  double voxel_m = 0.02;
  bool remove_statistical_outliers = true;
  int outlier_neighbours = 8;
  double outlier_std_ratio = 3.0;  // drop points whose mean k-NN distance is above mean + ratio · std
};

PointCloud DropNonFinite(const PointCloud& cloud);
PointCloud RangeFilter(const PointCloud& cloud, double min_range_m, double max_range_m);
// Statistical outlier removal: the mean distance to the k nearest neighbours, thresholded over the whole cloud.
PointCloud RemoveStatisticalOutliers(const PointCloud& cloud, int neighbours, double std_ratio);

// DropNonFinite, RangeFilter and voxel downsampling (the first point of each voxel, as VoxelDownsample keeps) in one
// pass with a flat hash set: a third of the time of the three in turn on a million points.
PointCloud FilterAndDownsample(const PointCloud& scan, const PreprocessSettings& settings);

// All of the above plus voxel downsampling, in the order that keeps the cost low (voxels before the k-NN filter).
PointCloud Preprocess(const PointCloud& scan, const PreprocessSettings& settings = {});

}  // namespace vantage::registration
