#pragma once

// A ground-truth world for the NBV unit tests: two 8 x 5 m rooms, 3 m high, joined by a 1 m door (2.1 m high) in a
// 0.2 m wall, with a 0.4 m column in room A; analytic ray-box casting stands in for the scanner.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vantage/geometry/angles.hpp"
#include "vantage/geometry/point_cloud.hpp"

namespace vantage::nbv::testing {

struct Box {
  Eigen::Vector3d min;
  Eigen::Vector3d max;
};

struct TwoRoomWorld {
  std::vector<Box> solids{
      {{-0.2, -0.2, -0.2}, {16.4, 5.2, 0.0}},  // floor slab
      {{-0.2, -0.2, 3.0}, {16.4, 5.2, 3.2}},   // ceiling slab
      {{-0.2, -0.2, 0.0}, {0.0, 5.2, 3.0}},    // west wall
      {{16.2, -0.2, 0.0}, {16.4, 5.2, 3.0}},   // east wall
      {{-0.2, -0.2, 0.0}, {16.4, 0.0, 3.0}},   // south wall
      {{-0.2, 5.0, 0.0}, {16.4, 5.2, 3.0}},    // north wall
      {{8.0, 0.0, 0.0}, {8.2, 2.0, 3.0}},      // middle wall, south of the door
      {{8.0, 3.0, 0.0}, {8.2, 5.0, 3.0}},      // middle wall, north of the door
      {{8.0, 2.0, 2.1}, {8.2, 3.0, 3.0}},      // lintel
      {{5.0, 1.2, 0.0}, {5.4, 1.6, 3.0}},      // column in room A
  };

  // Free interior: room A, the door opening, room B.
  static bool InsideBuilding(const Eigen::Vector2d& xy) {
    const bool room_a = xy.x() > 0.0 && xy.x() < 8.0 && xy.y() > 0.0 && xy.y() < 5.0;
    const bool door = xy.x() >= 8.0 && xy.x() <= 8.2 && xy.y() > 2.0 && xy.y() < 3.0;
    const bool room_b = xy.x() > 8.2 && xy.x() < 16.2 && xy.y() > 0.0 && xy.y() < 5.0;
    return room_a || door || room_b;
  }

  // Distance in the plane from a point to the nearest solid reaching into the robot's height band.
  double ClearanceInBand(const Eigen::Vector2d& xy, double band_min_z = 0.1, double band_max_z = 1.5) const {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Box& box : solids) {
      if (box.max.z() < band_min_z || box.min.z() > band_max_z) continue;
      const Eigen::Vector2d outside =
          (box.min.head<2>() - xy).cwiseMax(Eigen::Vector2d::Zero()).cwiseMax(xy - box.max.head<2>());
      nearest = std::min(nearest, outside.norm());
    }
    return nearest;
  }

  std::optional<double> Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Box& box : solids) {
      double t_near = -std::numeric_limits<double>::infinity();
      double t_far = std::numeric_limits<double>::infinity();
      for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(direction[axis]) < 1e-12) {
          if (origin[axis] < box.min[axis] || origin[axis] > box.max[axis]) t_near = t_far + 1.0;
          continue;
        }
        double t0 = (box.min[axis] - origin[axis]) / direction[axis];
        double t1 = (box.max[axis] - origin[axis]) / direction[axis];
        if (t0 > t1) std::swap(t0, t1);
        t_near = std::max(t_near, t0);
        t_far = std::min(t_far, t1);
      }
      if (t_near <= t_far && t_near > 0.0) nearest = std::min(nearest, t_near);
    }
    if (!std::isfinite(nearest)) return std::nullopt;
    return nearest;
  }

  // A scan from `origin`: one point per ray of a 360 deg x (fov) grid, mission frame, within [min, max] range.
  PointCloud Scan(const Eigen::Vector3d& origin, double step_deg = 0.5, double fov_min_deg = -60.0,
                  double fov_max_deg = 90.0, double min_range_m = 0.6, double max_range_m = 30.0) const {
    PointCloud cloud;
    for (double elevation = fov_min_deg; elevation <= fov_max_deg + 1e-9; elevation += step_deg) {
      for (double azimuth = 0.0; azimuth < 360.0; azimuth += step_deg) {
        const Eigen::Vector3d direction(std::cos(Radians(elevation)) * std::cos(Radians(azimuth)),
                                        std::cos(Radians(elevation)) * std::sin(Radians(azimuth)),
                                        std::sin(Radians(elevation)));
        const std::optional<double> range = Cast(origin, direction);
        if (range && *range >= min_range_m && *range <= max_range_m)
          cloud.points.push_back(origin + *range * direction);
      }
    }
    return cloud;
  }
};

}  // namespace vantage::nbv::testing
