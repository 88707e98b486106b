#pragma once

// Ground truth for NBTS: which surface samples the simulated thermal camera's shots of a scan see (in an image,
// within range, nothing of the world in between), from the true scanner pose, with the simulator's own camera model
// (sim::CameraPoseInScanner, its mount offset and error, and the data sheet's pinhole). Bench-only.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <tbb/parallel_for.h>

#include "sim/mesh_io/surface_sampling.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"

namespace vantage::nbv::bench {

inline void MarkThermallySensed(const sim::RayCaster& caster, const Eigen::Isometry3d& scanner_pose,
                                const sim::SimThermalCameraSettings& camera, int shots, double tilt_deg,
                                const std::vector<sim::SurfaceSample>& samples,
                                const std::vector<std::size_t>& candidates, std::vector<std::uint8_t>& sensed) {
  const drivers::CameraIntrinsics k = sim::NominalIntrinsics(camera);
  std::vector<Eigen::Isometry3d> world_to_camera;
  for (int shot = 0; shot < shots; ++shot)
    world_to_camera.push_back(
        (scanner_pose * sim::CameraPoseInScanner(camera, 360.0 * shot / shots, tilt_deg)).inverse());
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t n) {
    const std::size_t i = candidates[n];
    if (sensed[i] != 0) return;
    const Eigen::Vector3d& point = samples[i].point;
    for (const Eigen::Isometry3d& to_camera : world_to_camera) {
      const Eigen::Vector3d local = to_camera * point;
      if (local.z() <= 0.0) continue;
      const double u = k.fx_px * local.x() / local.z() + k.cx_px, v = k.fy_px * local.y() / local.z() + k.cy_px;
      if (u < 0.0 || v < 0.0 || u >= camera.width_px || v >= camera.height_px) continue;
      const double range = local.norm();
      if (range > camera.max_range_m) continue;
      const Eigen::Vector3d centre = to_camera.inverse().translation();
      const sim::RayHit hit = caster.Cast(centre, (point - centre) / range, range + 0.05);
      // The sample's own surface ends the ray; anything nearer hides it.
      if (hit.hit && hit.distance_m < range - std::max(0.02, 0.005 * range)) continue;
      sensed[i] = 1;
      return;
    }
  });
}

}  // namespace vantage::nbv::bench
