#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <random>

#include <Eigen/Geometry>

#include "drivers/thermal_camera.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_thermal_camera_settings.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

// The data sheet's pinhole: the fields of view over the sensor, the principal point at its centre.
drivers::CameraIntrinsics NominalIntrinsics(const SimThermalCameraSettings& settings);
// The camera's optical frame in the scanner frame: the head pans about the scanner's z axis, the camera tilts about
// the head's horizontal (y) axis through the scanner centre (up positive), then the mount.
Eigen::Isometry3d CameraPoseInScanner(const SimThermalCameraSettings& settings, double pan_deg, double tilt_deg);
// The vignetting loss at a pixel centre, kelvin.
double VignettingLossK(const SimThermalCameraSettings& settings, int u, int v);

// Renders thermal images of a world: each pixel reads the temperature (World::thermal) of the first surface its
// centre ray hits, less the vignetting loss, plus Gaussian noise. The same seed gives the same images bit for bit,
// however many threads render them.
class SimThermalCamera : public drivers::ThermalCamera {
 public:
  // `scanner_pose_world` gives the scanner's true pose when a shot is taken (the camera moves with the scanner).
  SimThermalCamera(const World& world, const RayCaster& caster, std::function<Eigen::Isometry3d()> scanner_pose_world,
                   std::uint64_t seed, SimThermalCameraSettings settings = {});

  drivers::ThermalImage Shoot(double pan_deg, double tilt_deg) override;
  drivers::ThermalImage ShootAt(const Eigen::Isometry3d& scanner_pose_world, double pan_deg, double tilt_deg);
  // The same camera (its vignetting and noise) in front of a uniform plate (sim/sensors/sim_flat_target.hpp).
  std::optional<drivers::ThermalImage> ShootFlatTarget() override;

 private:
  const World& world_;
  const RayCaster& caster_;
  std::function<Eigen::Isometry3d()> scanner_pose_world_;
  std::mt19937_64 rng_;
  SimThermalCameraSettings settings_;
};

}  // namespace vantage::sim
