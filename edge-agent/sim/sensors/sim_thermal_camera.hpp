#pragma once

#include <cstdint>
#include <functional>
#include <random>

#include <Eigen/Geometry>

#include "drivers/thermal_camera.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

// A FLIR A65 (MoPATD's camera) on the scanner head.
struct SimThermalCameraSettings {
  int width_px = 640;
  int height_px = 512;
  double horizontal_fov_deg = 45.0;
  double vertical_fov_deg = 37.0;
  double noise_sigma_k = 0.4;
  // The radial temperature loss MoPATD corrects for: zero at the image centre, growing with the squared distance
  // from it to this much at the corners.
  double vignetting_corner_loss_k = 1.5;
  // The mount, in the head frame at pan 0 (the scanner frame: x forward, z up, origin at the scanner centre): where
  // the camera sits, and its small mounting error (roll, pitch, yaw about x, y, z) from looking straight along x.
  Eigen::Vector3d mount_offset_m = Eigen::Vector3d(0.0, -0.12, 0.10);
  Eigen::Vector3d mount_error_rpy_deg = Eigen::Vector3d(0.3, -0.4, 0.5);
  double max_range_m = 100.0;
  double no_return_k = 250.0;  // what a pixel reads where no surface is (an open mesh)
};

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

 private:
  const World& world_;
  const RayCaster& caster_;
  std::function<Eigen::Isometry3d()> scanner_pose_world_;
  std::mt19937_64 rng_;
  SimThermalCameraSettings settings_;
};

}  // namespace vantage::sim
