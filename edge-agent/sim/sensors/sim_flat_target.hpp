#pragma once

#include <cstdint>

#include "drivers/thermal_camera.hpp"
#include "sim/sensors/sim_thermal_camera_settings.hpp"

namespace vantage::sim {

// MoPATD's flat uniform target (58.3.2): a plate at one temperature held square in front of the camera, large and
// near enough to fill its whole view.
struct FlatTargetSettings {
  double temperature_k = 293.15;
  double distance_m = 0.5;   // from the camera, along its view
  double half_size_m = 2.0;  // of the square plate; at 0.5 m it fills any view narrower than 150°
};

// The camera of `camera_settings` (its vignetting, noise and mount) shooting the plate in a world of its own; pixel
// values come from the plate's temperature through the camera model, never from the vignetting directly. `seed` keys
// the noise.
drivers::ThermalImage ShootSimFlatTarget(const SimThermalCameraSettings& camera_settings,
                                         const FlatTargetSettings& target, std::uint64_t seed);

}  // namespace vantage::sim
