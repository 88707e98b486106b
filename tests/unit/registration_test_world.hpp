#pragma once

// Ground truth for the registration tests: axis-aligned ray-cast rooms (exact poses known), and a lab room with two
// registered-scan fixtures shared by the tests of several modules.

#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/registration/combined_map.hpp"
#include "vantage/registration/preprocess.hpp"

namespace vantage::registration {

inline constexpr double kDeg = M_PI / 180.0;

struct Box {
  Eigen::Vector3d min, max;
};

// An axis-aligned world: the room's interior (rays exit it) and solid boxes inside it (rays enter them).
struct World {
  Box room;
  std::vector<Box> solids;
};

// Slab intersection: entry and exit distances along the ray, false when it misses.
inline bool Slabs(const Box& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double& enter,
                  double& exit) {
  enter = -1e9;
  exit = 1e9;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-12) {
      if (origin[axis] < box.min[axis] || origin[axis] > box.max[axis]) return false;
      continue;
    }
    double t1 = (box.min[axis] - origin[axis]) / direction[axis];
    double t2 = (box.max[axis] - origin[axis]) / direction[axis];
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    exit = std::min(exit, t2);
  }
  return enter <= exit;
}

inline World LabRoom() {
  World world;
  world.room = {{0, 0, 0}, {8, 6, 3}};
  world.solids = {
      {{1.0, 1.0, 0.0}, {1.4, 1.4, 3.0}},   // column
      {{5.5, 4.2, 0.0}, {5.9, 4.6, 3.0}},   // column
      {{6.0, 0.3, 0.0}, {7.2, 1.2, 0.8}},   // cabinet
      {{3.0, 4.3, 0.0}, {4.6, 5.2, 0.75}},  // table
      {{0.0, 2.0, 2.5}, {8.0, 2.3, 3.0}},   // beam under the ceiling
  };
  return world;
}

// A corridor far longer than the scanner's range: nothing constrains motion along X.
inline World Corridor() {
  World world;
  world.room = {{-200, -1.0, 0}, {200, 1.0, 3}};
  return world;
}

// TLS scan of `world` from `pose` (scanner frame out): 360° × (−60…90°), `step_deg` steps, 1 mm range noise.
inline PointCloud ScanWorld(const World& world, const Eigen::Isometry3d& pose, double step_deg,
                            double max_range_m = 70.0, std::uint64_t seed = 7) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 0.001);
  PointCloud scan;
  const Eigen::Vector3d origin = pose.translation();
  for (double elevation = -60.0; elevation <= 90.0; elevation += step_deg) {
    for (double azimuth = 0.0; azimuth < 360.0; azimuth += step_deg) {
      const Eigen::Vector3d local(std::cos(elevation * kDeg) * std::cos(azimuth * kDeg),
                                  std::cos(elevation * kDeg) * std::sin(azimuth * kDeg), std::sin(elevation * kDeg));
      const Eigen::Vector3d direction = pose.linear() * local;
      double enter, exit;
      if (!Slabs(world.room, origin, direction, enter, exit)) continue;
      double range = exit;
      for (const Box& solid : world.solids) {
        if (Slabs(solid, origin, direction, enter, exit) && enter > 0.0) range = std::min(range, enter);
      }
      if (range > max_range_m) continue;
      scan.points.push_back(local * (range + noise(random)));
    }
  }
  return scan;
}

inline Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& pose, const Eigen::Vector3d& offset_m, double yaw_deg) {
  Eigen::Isometry3d perturbed = pose;
  perturbed.linear() = Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) * pose.linear();
  perturbed.translation() += offset_m;
  return perturbed;
}

inline double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The lab room scanned from two poses: 0.3° scans (≈ 500k points, what the live loop sees), 0.6° ones for the tests
// that check behaviour rather than speed, and a combined map holding the first scan.
class RoomRegistration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new World(LabRoom());
    pose_a_ = PlanarPose(2.2, 2.8, 0.0, 1.4);
    pose_b_ = PlanarPose(5.0, 3.3, 20.0 * kDeg, 1.4);
    // 0.3° steps: ≈ 500k points, the size the live loop sees.
    scan_a_ = new PointCloud(ScanWorld(*world_, pose_a_, 0.3));
    scan_b_ = new PointCloud(ScanWorld(*world_, pose_b_, 0.3, 70.0, 11));
    // 0.6° steps for the tests that check behaviour rather than speed.
    scan_a_small_ = new PointCloud(ScanWorld(*world_, pose_a_, 0.6, 70.0, 13));
    scan_b_small_ = new PointCloud(ScanWorld(*world_, pose_b_, 0.6, 70.0, 17));
    map_ = new CombinedMap();
    map_->Put("a", Preprocess(*scan_a_), pose_a_);
  }
  static void TearDownTestSuite() {
    delete world_;
    delete scan_a_;
    delete scan_b_;
    delete scan_a_small_;
    delete scan_b_small_;
    delete map_;
  }
  inline static World* world_ = nullptr;
  inline static Eigen::Isometry3d pose_a_, pose_b_;
  inline static PointCloud *scan_a_ = nullptr, *scan_b_ = nullptr, *scan_a_small_ = nullptr, *scan_b_small_ = nullptr;
  inline static CombinedMap* map_ = nullptr;
};

}  // namespace vantage::registration
