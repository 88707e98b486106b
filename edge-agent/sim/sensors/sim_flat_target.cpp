#include "sim/sensors/sim_flat_target.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/thermal_field.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

drivers::ThermalImage ShootSimFlatTarget(const SimThermalCameraSettings& camera_settings,
                                         const FlatTargetSettings& target, std::uint64_t seed) {
  if (!std::isfinite(target.temperature_k) || target.temperature_k <= 0.0 || !(target.distance_m > 0.0) ||
      !(target.half_size_m > 0.0) || !std::isfinite(target.distance_m) || !std::isfinite(target.half_size_m)) {
    throw std::invalid_argument("flat target: temperature, distance and size must be finite and positive");
  }
  // The plate is square to the camera's view at pan 0, tilt 0: in the scanner frame the camera looks along +x from
  // its mount, so the plate stands at x = mount + distance, facing −x.
  const Eigen::Isometry3d camera = CameraPoseInScanner(camera_settings, 0.0, 0.0);
  const Eigen::Vector3d centre = camera.translation() + target.distance_m * camera.linear().col(2);
  const Eigen::Vector3d right = camera.linear().col(0), down = camera.linear().col(1);
  const double h = target.half_size_m;
  World world;
  world.name = "flat_target";
  world.mesh.vertices = {centre - h * right - h * down, centre + h * right - h * down, centre + h * right + h * down,
                         centre - h * right + h * down};
  world.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  world.mesh.classes = {SurfaceClass::kWall, SurfaceClass::kWall};
  world.thermal = UniformThermalField(world.mesh, target.temperature_k);
  const RayCaster caster(world.mesh);
  SimThermalCamera shooter(
      world, caster, [] { return Eigen::Isometry3d::Identity(); }, seed, camera_settings);
  return shooter.ShootAt(Eigen::Isometry3d::Identity(), 0.0, 0.0);
}

}  // namespace vantage::sim
