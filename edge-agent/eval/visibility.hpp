#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "eval/sampled_surface.hpp"
#include "eval/visibility_settings.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::eval {

// True when the scanner at `viewpoint` sees `point` of a surface with exposed-side `normal`: the viewpoint is in front
// of the surface, within range and the vertical field of view, and the ray towards the point first meets the surface
// within hit_tolerance_m of it.
bool Sees(const sim::RayCaster& caster, const Eigen::Vector3d& viewpoint, const Eigen::Vector3d& point,
          const Eigen::Vector3d& normal, const VisibilitySettings& settings);

// Per sample, 1 when at least one viewpoint sees it. The readable serial loop; VisibleSamples is the parallel one.
std::vector<std::uint8_t> VisibleSamplesSerial(const sim::RayCaster& caster, const SampledSurface& surface,
                                               const std::vector<Eigen::Vector3d>& viewpoints,
                                               const VisibilitySettings& settings);
// The same in parallel, trying each sample's nearest viewpoints first (most samples are seen from one of them).
std::vector<std::uint8_t> VisibleSamples(const sim::RayCaster& caster, const SampledSurface& surface,
                                         const std::vector<Eigen::Vector3d>& viewpoints,
                                         const VisibilitySettings& settings);

// The visible surface of a world: the viewpoints it is seen from and, per sample, whether it is seen.
struct VisibleSurface {
  std::vector<Eigen::Vector3d> viewpoints;
  std::vector<std::uint8_t> visible;
};
VisibleSurface ComputeVisibleSurface(const sim::World& world, const SampledSurface& surface,
                                     const VisibilitySettings& settings = {});

}  // namespace vantage::eval
