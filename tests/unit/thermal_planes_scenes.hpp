#pragma once

// Analytic ground truth for the plane map's tests: scenes of rectangles (walls with their openings cut out, floors,
// ceilings), ray-cast from scanner positions with range noise, and each ground-truth plane's visible part (its area
// and centre, found by casting a ray to every 4 cm cell of it), so the indexes dc, dv and a of the wall-climbing
// paper (IV.B) can be asserted plane by plane.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "vantage/geometry/angles.hpp"
#include "vantage/geometry/point_cloud.hpp"
#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/plane_map.hpp"

namespace vantage::thermal_model::test {

// A rectangle corner + s·edge_u + t·edge_v (s, t in [0, 1]), part of ground-truth plane `plane`.
struct Rectangle {
  Eigen::Vector3d corner;
  Eigen::Vector3d edge_u;
  Eigen::Vector3d edge_v;
  int plane = 0;
};

struct GroundTruthPlane {
  PlaneLabel label = PlaneLabel::kWall;
  Eigen::Vector3d normal;  // towards the scanners
  std::string name;
};

struct Scene {
  std::vector<Rectangle> rectangles;
  std::vector<GroundTruthPlane> planes;

  // A plane made of rectangles; returns its index.
  int AddPlane(PlaneLabel label, const Eigen::Vector3d& normal, const std::string& name) {
    planes.push_back({label, normal.normalized(), name});
    return static_cast<int>(planes.size()) - 1;
  }
  void Add(int plane, const Eigen::Vector3d& corner, const Eigen::Vector3d& edge_u, const Eigen::Vector3d& edge_v) {
    rectangles.push_back({corner, edge_u, edge_v, plane});
  }
  // An axis-aligned rectangle on the plane axis = value spanning [min, max] in the other two axes.
  void AddAxisRectangle(int plane, int axis, double value, const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
    const int a = (axis + 1) % 3;
    const int b = (axis + 2) % 3;
    Eigen::Vector3d corner = Eigen::Vector3d::Zero();
    corner[axis] = value;
    corner[a] = min.x();
    corner[b] = min.y();
    Eigen::Vector3d edge_u = Eigen::Vector3d::Zero();
    Eigen::Vector3d edge_v = Eigen::Vector3d::Zero();
    edge_u[a] = max.x() - min.x();
    edge_v[b] = max.y() - min.y();
    Add(plane, corner, edge_u, edge_v);
  }

  // The nearest rectangle hit along the ray (distance, rectangle index).
  std::optional<std::pair<double, std::size_t>> Cast(const Eigen::Vector3d& origin,
                                                     const Eigen::Vector3d& direction) const {
    std::optional<std::pair<double, std::size_t>> nearest;
    for (std::size_t i = 0; i < rectangles.size(); ++i) {
      const Rectangle& r = rectangles[i];
      const Eigen::Vector3d normal = r.edge_u.cross(r.edge_v);
      const double denominator = normal.dot(direction);
      if (std::abs(denominator) < 1e-12) continue;
      const double t = normal.dot(r.corner - origin) / denominator;
      if (t <= 1e-6 || (nearest && t >= nearest->first)) continue;
      const Eigen::Vector3d local = origin + t * direction - r.corner;
      const double s = local.dot(r.edge_u) / r.edge_u.squaredNorm();
      const double q = local.dot(r.edge_v) / r.edge_v.squaredNorm();
      if (s < 0.0 || s > 1.0 || q < 0.0 || q > 1.0) continue;
      nearest = std::make_pair(t, i);
    }
    return nearest;
  }
};

struct ScannerSettings {
  double step_deg = 0.3;
  double min_elevation_deg = -60.0;
  double max_elevation_deg = 90.0;
  double min_range_m = 0.6;
  double noise_m = 0.002;
  double outlier_share = 0.0;  // rays that return from a random range short of the surface
  std::uint64_t seed = 1;
};

// The points a TLS at `pose` sees, in its scanner frame.
inline PointCloud ScanScene(const Scene& scene, const Eigen::Isometry3d& pose, const ScannerSettings& settings = {}) {
  std::mt19937_64 generator(settings.seed);
  std::normal_distribution<double> noise(0.0, settings.noise_m);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  PointCloud cloud;
  const double step = Radians(settings.step_deg);
  for (double elevation = Radians(settings.min_elevation_deg); elevation <= Radians(settings.max_elevation_deg);
       elevation += step) {
    const int columns = std::max(1, static_cast<int>(std::round(2.0 * M_PI * std::cos(elevation) / step)));
    for (int column = 0; column < columns; ++column) {
      const double azimuth = 2.0 * M_PI * column / columns;
      const Eigen::Vector3d local(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                  std::sin(elevation));
      const Eigen::Vector3d direction = pose.linear() * local;
      const auto hit = scene.Cast(pose.translation(), direction);
      if (!hit || hit->first < settings.min_range_m) continue;
      double range = hit->first + noise(generator);
      if (settings.outlier_share > 0.0 && uniform(generator) < settings.outlier_share) {
        range = settings.min_range_m + uniform(generator) * (hit->first - settings.min_range_m);
      }
      cloud.points.push_back(local * range);
    }
  }
  return cloud;
}

// A ground-truth plane's part some scanner sees: area and area centre (cells of `cell_m`).
struct VisiblePart {
  double area_m2 = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};

inline VisiblePart Visible(const Scene& scene, int plane, const std::vector<Eigen::Isometry3d>& poses,
                           const ScannerSettings& settings = {}, double cell_m = 0.04) {
  VisiblePart part;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < scene.rectangles.size(); ++i) {
    const Rectangle& r = scene.rectangles[i];
    if (r.plane != plane) continue;
    const int nu = std::max(1, static_cast<int>(std::round(r.edge_u.norm() / cell_m)));
    const int nv = std::max(1, static_cast<int>(std::round(r.edge_v.norm() / cell_m)));
    const double cell_area = r.edge_u.norm() * r.edge_v.norm() / (nu * nv);
    for (int a = 0; a < nu; ++a) {
      for (int b = 0; b < nv; ++b) {
        const Eigen::Vector3d p = r.corner + (a + 0.5) / nu * r.edge_u + (b + 0.5) / nv * r.edge_v;
        bool seen = false;
        for (const Eigen::Isometry3d& pose : poses) {
          const Eigen::Vector3d to = p - pose.translation();
          const double range = to.norm();
          const Eigen::Vector3d local = pose.linear().transpose() * (to / range);
          const double elevation = Degrees(std::asin(std::clamp(local.z(), -1.0, 1.0)));
          if (range < settings.min_range_m || elevation < settings.min_elevation_deg) continue;
          const auto hit = scene.Cast(pose.translation(), to / range);
          if (hit && hit->first > range - 1e-6) {
            seen = true;
            break;
          }
        }
        if (!seen) continue;
        part.area_m2 += cell_area;
        weighted += cell_area * p;
      }
    }
  }
  if (part.area_m2 > 0.0) part.centre = weighted / part.area_m2;
  return part;
}

inline Eigen::Isometry3d ScannerPose(double x, double y, double z, double yaw_deg = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(Radians(yaw_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

// A closed box room [min, max] (its six faces facing inwards, one ground-truth plane each).
inline void AddBoxRoom(Scene& scene, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3;
    const int b = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      normal[axis] = side == 0 ? 1.0 : -1.0;
      const PlaneLabel label = axis != 2 ? PlaneLabel::kWall : (side == 0 ? PlaneLabel::kFloor : PlaneLabel::kCeiling);
      const int plane = scene.AddPlane(label, normal, "box face");
      scene.AddAxisRectangle(plane, axis, side == 0 ? min[axis] : max[axis], {min[a], min[b]}, {max[a], max[b]});
    }
  }
}

// The paper's indexes (IV.B) of one estimated plane against a ground-truth plane.
struct PlaneIndexes {
  double dc_m = 0.0;  // distance between the centres
  double dv_m = 0.0;  // largest distance of an estimated vertex from the ground-truth plane
  double angle_deg = 0.0;
};

inline PlaneIndexes Indexes(const Plane& estimated, const Eigen::Vector3d& normal, const Eigen::Vector3d& centre) {
  PlaneIndexes indexes;
  indexes.dc_m = (estimated.centroid - centre).norm();
  for (const Eigen::Vector3d& vertex : estimated.vertices) {
    indexes.dv_m = std::max(indexes.dv_m, std::abs(normal.dot(vertex - centre)));
  }
  indexes.angle_deg = Degrees(std::acos(std::clamp(estimated.normal.dot(normal), -1.0, 1.0)));
  return indexes;
}

// The estimated plane matching a ground-truth one: same side, within 5°, the nearest to its centre along the normal
// and then in the plane; nullptr when none is within 5 cm of the plane.
inline const Plane* Match(const std::vector<Plane>& planes, const Eigen::Vector3d& normal,
                          const Eigen::Vector3d& centre) {
  const Plane* best = nullptr;
  double best_score = 1e9;
  for (const Plane& plane : planes) {
    if (plane.normal.dot(normal) < std::cos(Radians(5.0))) continue;
    const double off = std::abs(plane.normal.dot(centre) - plane.offset_m);
    if (off > 0.05) continue;
    const double score = off + 0.01 * (plane.centroid - centre).norm();
    if (score < best_score) {
      best_score = score;
      best = &plane;
    }
  }
  return best;
}

// Every ground-truth plane's match within dc, dv and the angle, with its label; returns the matches.
inline std::vector<const Plane*> ExpectPlanesFound(const Scene& scene, const std::vector<Plane>& planes,
                                                   const std::vector<Eigen::Isometry3d>& poses, double max_dc_m,
                                                   double max_dv_m, double max_angle_deg,
                                                   const ScannerSettings& settings = {}) {
  std::vector<const Plane*> matches;
  for (int i = 0; i < static_cast<int>(scene.planes.size()); ++i) {
    const GroundTruthPlane& truth = scene.planes[static_cast<std::size_t>(i)];
    const VisiblePart part = Visible(scene, i, poses, settings);
    const Plane* match = Match(planes, truth.normal, part.centre);
    matches.push_back(match);
    if (part.area_m2 < 1.0) continue;
    SCOPED_TRACE(truth.name + " at " + std::to_string(part.centre.x()) + ", " + std::to_string(part.centre.y()) + ", " +
                 std::to_string(part.centre.z()));
    EXPECT_NE(match, nullptr);
    if (match == nullptr) continue;
    const PlaneIndexes indexes = Indexes(*match, truth.normal, part.centre);
    EXPECT_LE(indexes.dc_m, max_dc_m);
    EXPECT_LE(indexes.dv_m, max_dv_m);
    EXPECT_LE(indexes.angle_deg, max_angle_deg);
    EXPECT_EQ(LabelName(match->label), LabelName(truth.label));
    EXPECT_NEAR(match->area_m2, part.area_m2, 0.05 * part.area_m2 + 0.1);
  }
  return matches;
}

}  // namespace vantage::thermal_model::test

namespace vantage::thermal_model::test {

// The planes as one line each, for failure messages.
inline std::string Describe(const std::vector<Plane>& planes) {
  std::string text;
  char line[256];
  for (const Plane& p : planes) {
    std::snprintf(line, sizeof line,
                  "#%u %s n=(%.3f %.3f %.3f) d=%.3f c=(%.2f %.2f %.2f) area=%.2f holes=%zu v=%zu pts=%llu\n", p.id,
                  std::string(LabelName(p.label)).c_str(), p.normal.x(), p.normal.y(), p.normal.z(), p.offset_m,
                  p.centroid.x(), p.centroid.y(), p.centroid.z(), p.area_m2, p.holes.size(), p.vertices.size(),
                  static_cast<unsigned long long>(p.points));
    text += line;
  }
  return text;
}

// The planes of a map built from scans of `scene` at `poses`, scan i's noise seeded first_seed + i.
inline std::vector<Plane> BuildPlanes(const Scene& scene, const std::vector<Eigen::Isometry3d>& poses,
                                      std::uint64_t first_seed) {
  PlaneMap map;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    ScannerSettings scanner;
    scanner.seed = first_seed + i;
    map.AddScan("scan" + std::to_string(i), poses[i], ScanScene(scene, poses[i], scanner));
  }
  return map.Planes();
}

}  // namespace vantage::thermal_model::test
