#include "eval/visibility.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "eval/viewpoints.hpp"
#include "vantage/geometry/kdtree.hpp"

namespace vantage::eval {

bool Sees(const sim::RayCaster& caster, const Eigen::Vector3d& viewpoint, const Eigen::Vector3d& point,
          const Eigen::Vector3d& normal, const VisibilitySettings& settings) {
  const Eigen::Vector3d ray = point - viewpoint;
  // Only the exposed side of a surface is seen; behind it is the inside of a solid.
  if (normal.dot(ray) >= 0.0) return false;
  const double distance = ray.norm();
  if (distance < settings.min_range_m || distance > settings.max_range_m) return false;
  const double elevation_deg = std::atan2(ray.z(), ray.head<2>().norm()) * 180.0 / std::numbers::pi;
  if (elevation_deg < settings.fov_min_deg || elevation_deg > settings.fov_max_deg) return false;
  const sim::RayHit hit = caster.Cast(viewpoint, ray / distance, distance + settings.hit_tolerance_m);
  return hit.hit && hit.distance_m >= distance - settings.hit_tolerance_m;
}

std::vector<std::uint8_t> VisibleSamplesSerial(const sim::RayCaster& caster, const SampledSurface& surface,
                                               const std::vector<Eigen::Vector3d>& viewpoints,
                                               const VisibilitySettings& settings) {
  std::vector<std::uint8_t> visible(surface.samples.size(), 0);
  for (std::size_t i = 0; i < surface.samples.size(); ++i) {
    for (const Eigen::Vector3d& viewpoint : viewpoints) {
      if (Sees(caster, viewpoint, surface.samples[i].point, surface.normals[i], settings)) {
        visible[i] = 1;
        break;
      }
    }
  }
  return visible;
}

std::vector<std::uint8_t> VisibleSamples(const sim::RayCaster& caster, const SampledSurface& surface,
                                         const std::vector<Eigen::Vector3d>& viewpoints,
                                         const VisibilitySettings& settings) {
  constexpr std::size_t kNearestFirst = 8;
  std::vector<std::uint8_t> visible(surface.samples.size(), 0);
  if (viewpoints.empty()) return visible;
  // Few viewpoints, many queries: small leaves.
  const PointKdTree tree(viewpoints, 8);
  const std::size_t nearest_count = std::min(kNearestFirst, viewpoints.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, surface.samples.size(), 256),
      [&](const tbb::blocked_range<std::size_t>& range) {
        std::array<std::uint32_t, kNearestFirst> nearest;
        std::array<double, kNearestFirst> squared;
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
          const Eigen::Vector3d& point = surface.samples[i].point;
          const Eigen::Vector3d& normal = surface.normals[i];
          const auto sees = [&](std::size_t v) { return Sees(caster, viewpoints[v], point, normal, settings); };
          const std::size_t found = tree.KNearest(point, nearest_count, nearest.data(), squared.data());
          bool seen = std::any_of(nearest.begin(), nearest.begin() + found, sees);
          for (std::size_t v = 0; v < viewpoints.size() && !seen; ++v) {
            // The nearest ones were tried already.
            if (std::find(nearest.begin(), nearest.begin() + found, v) == nearest.begin() + found) {
              seen = sees(v);
            }
          }
          visible[i] = seen ? 1 : 0;
        }
      });
  return visible;
}

VisibleSurface ComputeVisibleSurface(const sim::World& world, const SampledSurface& surface,
                                     const VisibilitySettings& settings) {
  VisibleSurface visible;
  visible.viewpoints = ReachableViewpoints(world, settings);
  const sim::RayCaster caster(world.mesh);
  visible.visible = VisibleSamples(caster, surface, visible.viewpoints, settings);
  return visible;
}

}  // namespace vantage::eval
