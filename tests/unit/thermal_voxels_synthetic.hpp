#pragma once

// Analytic planes and synthetic thermal points for the thermal voxel, orthoimage, anomaly and door tests.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/plane_projection.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"
#include "vantage/thermal_model/thermal_voxel_model.hpp"

namespace vantage::thermal_model::synthetic {

// A plane through `rings` (outline first, then holes, in the mission frame), its orientation fixed so the outline is
// counter-clockwise and the holes clockwise seen against `normal`.
inline Plane MakePlane(std::uint32_t id, PlaneLabel label, const Eigen::Vector3d& normal,
                       std::vector<Eigen::Vector3d> outline, std::vector<std::vector<Eigen::Vector3d>> holes = {}) {
  Plane plane;
  plane.id = id;
  plane.label = label;
  plane.normal = normal.normalized();
  plane.offset_m = plane.normal.dot(outline.front());
  plane.centroid = Eigen::Vector3d::Zero();
  for (const auto& vertex : outline) plane.centroid += vertex / static_cast<double>(outline.size());
  const PlaneFrame frame = FrameOnPlane(plane.normal, plane.offset_m, plane.centroid);
  if (SignedArea(ProjectOntoPlane(outline, frame)) < 0) std::reverse(outline.begin(), outline.end());
  for (auto& hole : holes) {
    if (SignedArea(ProjectOntoPlane(hole, frame)) > 0) std::reverse(hole.begin(), hole.end());
  }
  Polygon2 polygon{ProjectOntoPlane(outline, frame), {}};
  for (const auto& hole : holes) polygon.holes.push_back(ProjectOntoPlane(hole, frame));
  plane.area_m2 = Area(polygon);
  plane.vertices = std::move(outline);
  plane.holes = std::move(holes);
  return plane;
}

// The wall x = x_m from y0 to y1 and z 0 to height, facing +x (into the room at x > x_m).
inline Plane WallAtX(std::uint32_t id, double x_m, double y0_m, double y1_m, double height_m,
                     std::vector<std::vector<Eigen::Vector3d>> holes = {}) {
  return MakePlane(id, PlaneLabel::kWall, Eigen::Vector3d::UnitX(),
                   {{x_m, y0_m, 0}, {x_m, y1_m, 0}, {x_m, y1_m, height_m}, {x_m, y0_m, height_m}}, std::move(holes));
}

// The floor z = 0 over [x0, x1] × [y0, y1].
inline Plane FloorRect(std::uint32_t id, double x0_m, double x1_m, double y0_m, double y1_m) {
  return MakePlane(id, PlaneLabel::kFloor, Eigen::Vector3d::UnitZ(),
                   {{x0_m, y0_m, 0}, {x1_m, y0_m, 0}, {x1_m, y1_m, 0}, {x0_m, y1_m, 0}});
}

using TemperatureField = std::function<double(const Eigen::Vector3d&)>;

struct SampleSpec {
  double spacing_m = 0.02;         // the points' grid on the plane
  double noise_k = 0.4;            // Gaussian temperature noise
  double scatter_m = 0.005;        // Gaussian range noise across the plane
  double coverage_min_u_m = -1e9;  // the scan sees the part of the plane's frame with u in [min, max]
  double coverage_max_u_m = 1e9;
  std::uint32_t seed = 1;
};

// Points on a grid of the plane's polygon (jittered by half the spacing), each the field's temperature plus noise,
// weight 1 .. 2.
inline ThermalPoints SamplePlane(const Plane& plane, const TemperatureField& field, const SampleSpec& spec) {
  const PlaneFrame frame = FrameOnPlane(plane.normal, plane.offset_m, plane.centroid);
  Polygon2 polygon{ProjectOntoPlane(plane.vertices, frame), {}};
  for (const auto& hole : plane.holes) polygon.holes.push_back(ProjectOntoPlane(hole, frame));
  Eigen::Vector2d low = polygon.outline.front();
  Eigen::Vector2d high = low;
  for (const auto& vertex : polygon.outline) {
    low = low.cwiseMin(vertex);
    high = high.cwiseMax(vertex);
  }
  std::mt19937 random(spec.seed);
  std::uniform_real_distribution<double> jitter(-0.5 * spec.spacing_m, 0.5 * spec.spacing_m);
  std::uniform_real_distribution<double> weight(1.0, 2.0);
  std::normal_distribution<double> noise(0.0, spec.noise_k);
  std::normal_distribution<double> scatter(0.0, spec.scatter_m);
  ThermalPoints points;
  for (double u = low.x() + 0.5 * spec.spacing_m; u < high.x(); u += spec.spacing_m) {
    for (double v = low.y() + 0.5 * spec.spacing_m; v < high.y(); v += spec.spacing_m) {
      const Eigen::Vector2d uv(u + jitter(random), v + jitter(random));
      if (uv.x() < spec.coverage_min_u_m || uv.x() > spec.coverage_max_u_m || !Contains(polygon, uv)) continue;
      const Eigen::Vector3d surface = LiftFromPlane(uv, frame);
      points.points_mission.push_back(surface + scatter(random) * frame.normal);
      points.temperature_c.push_back(static_cast<float>(field(surface) + noise(random)));
      points.weight.push_back(static_cast<float>(weight(random)));
    }
  }
  return points;
}

inline void Append(ThermalPoints& into, const ThermalPoints& more) {
  into.points_mission.insert(into.points_mission.end(), more.points_mission.begin(), more.points_mission.end());
  into.temperature_c.insert(into.temperature_c.end(), more.temperature_c.begin(), more.temperature_c.end());
  into.weight.insert(into.weight.end(), more.weight.begin(), more.weight.end());
}

}  // namespace vantage::thermal_model::synthetic
