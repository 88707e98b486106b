#include "eval/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "eval/viewpoints.hpp"

namespace vantage::eval {

bool Sees(const sim::RayCaster& caster, const Eigen::Vector3d& viewpoint, const Eigen::Vector3d& point,
          const VisibilitySettings& settings) {
  const Eigen::Vector3d ray = point - viewpoint;
  const double distance = ray.norm();
  if (distance < settings.min_range_m || distance > settings.max_range_m) return false;
  const double elevation_deg = std::atan2(ray.z(), ray.head<2>().norm()) * 180.0 / std::numbers::pi;
  if (elevation_deg < settings.fov_min_deg || elevation_deg > settings.fov_max_deg) return false;
  const sim::RayHit hit = caster.Cast(viewpoint, ray / distance, distance + settings.hit_tolerance_m);
  return hit.hit && hit.distance_m >= distance - settings.hit_tolerance_m;
}

std::vector<std::uint8_t> VisibleSamplesSerial(const sim::RayCaster& caster,
                                               const std::vector<sim::SurfaceSample>& samples,
                                               const std::vector<Eigen::Vector3d>& viewpoints,
                                               const VisibilitySettings& settings) {
  std::vector<std::uint8_t> visible(samples.size(), 0);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (const Eigen::Vector3d& viewpoint : viewpoints) {
      if (Sees(caster, viewpoint, samples[i].point, settings)) {
        visible[i] = 1;
        break;
      }
    }
  }
  return visible;
}

std::vector<std::uint8_t> VisibleSamples(const sim::RayCaster& caster, const std::vector<sim::SurfaceSample>& samples,
                                         const std::vector<Eigen::Vector3d>& viewpoints,
                                         const VisibilitySettings& settings) {
  constexpr std::size_t kNearestFirst = 8;
  std::vector<std::uint8_t> visible(samples.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, samples.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      std::vector<std::size_t> order(viewpoints.size());
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        const Eigen::Vector3d& point = samples[i].point;
                        std::iota(order.begin(), order.end(), std::size_t{0});
                        const auto nearer = [&](std::size_t a, std::size_t b) {
                          return (viewpoints[a] - point).squaredNorm() < (viewpoints[b] - point).squaredNorm();
                        };
                        const std::size_t first = std::min(kNearestFirst, order.size());
                        std::partial_sort(order.begin(), order.begin() + first, order.end(), nearer);
                        for (std::size_t v : order) {
                          if (Sees(caster, viewpoints[v], point, settings)) {
                            visible[i] = 1;
                            break;
                          }
                        }
                      }
                    });
  return visible;
}

VisibleSurface ComputeVisibleSurface(const sim::World& world, const std::vector<sim::SurfaceSample>& samples,
                                     const VisibilitySettings& settings) {
  VisibleSurface surface;
  surface.viewpoints = ReachableViewpoints(world, settings);
  const sim::RayCaster caster(world.mesh);
  surface.visible = VisibleSamples(caster, samples, surface.viewpoints, settings);
  return surface;
}

}  // namespace vantage::eval
