// Range, noise and outlier filtering of a raw scan (BIMBot 3.2.3).

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/registration/preprocess.hpp"

namespace vantage::registration {
namespace {

TEST(Preprocess, DropsNonFiniteOutOfRangeAndIsolatedPoints) {
  PointCloud cloud;
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20000; ++i) cloud.points.emplace_back(2.0 + u(random), u(random), 0.001 * u(random));
  cloud.points.emplace_back(std::nan(""), 0, 0);
  cloud.points.emplace_back(INFINITY, 0, 0);
  cloud.points.emplace_back(0.1, 0, 0);      // closer than the near limit
  cloud.points.emplace_back(100.0, 0, 0);    // beyond the far limit
  cloud.points.emplace_back(2.0, 0.0, 0.8);  // isolated above the plane
  PreprocessSettings settings;
  settings.voxel_m = 0.0;
  // The range window, as a point's distance from the scanner; NaN and infinite points lie outside it too.
  const auto outside_window = [&](const Eigen::Vector3d& p) {
    return !(p.norm() >= settings.min_range_m && p.norm() <= settings.max_range_m);
  };
  ASSERT_EQ(std::count_if(cloud.points.begin(), cloud.points.end(), outside_window), 4);
  const PointCloud out = Preprocess(cloud, settings);
  EXPECT_GE(out.size(), 19900u);  // the patch's corners may go too: they have half the neighbours
  EXPECT_LE(out.size(), 20000u);
  for (const Eigen::Vector3d& p : out.points) EXPECT_LT(std::abs(p.z()), 0.01);
  // The near and far points are within the patch's z band, so the check above cannot show they were dropped.
  for (const Eigen::Vector3d& p : out.points) {
    EXPECT_TRUE(p.allFinite());
    EXPECT_FALSE(outside_window(p)) << p.transpose();
  }
}

}  // namespace
}  // namespace vantage::registration
