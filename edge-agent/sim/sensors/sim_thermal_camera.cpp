#include "sim/sensors/sim_thermal_camera.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "sim/sensors/keyed_noise.hpp"
#include "sim/sensors/sim_flat_target.hpp"

namespace vantage::sim {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

}  // namespace

drivers::CameraIntrinsics NominalIntrinsics(const SimThermalCameraSettings& settings) {
  drivers::CameraIntrinsics intrinsics;
  intrinsics.cx_px = settings.width_px / 2.0;
  intrinsics.cy_px = settings.height_px / 2.0;
  intrinsics.fx_px = intrinsics.cx_px / std::tan(settings.horizontal_fov_deg * kRad / 2);
  intrinsics.fy_px = intrinsics.cy_px / std::tan(settings.vertical_fov_deg * kRad / 2);
  return intrinsics;
}

Eigen::Isometry3d CameraPoseInScanner(const SimThermalCameraSettings& settings, double pan_deg, double tilt_deg) {
  const Eigen::Vector3d& rpy = settings.mount_error_rpy_deg;
  const Eigen::Matrix3d mount_error = (Eigen::AngleAxisd(rpy.z() * kRad, Eigen::Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(rpy.y() * kRad, Eigen::Vector3d::UnitY()) *
                                       Eigen::AngleAxisd(rpy.x() * kRad, Eigen::Vector3d::UnitX()))
                                          .toRotationMatrix();
  // Optical axes in the head frame: x (right) is the head's −y, y (down) its −z, z (the view) its x.
  Eigen::Matrix3d optical;
  optical.col(0) = -Eigen::Vector3d::UnitY();
  optical.col(1) = -Eigen::Vector3d::UnitZ();
  optical.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = settings.mount_offset_m;
  mount.linear() = mount_error * optical;
  return Eigen::Isometry3d(Eigen::AngleAxisd(pan_deg * kRad, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(-tilt_deg * kRad, Eigen::Vector3d::UnitY())) *
         mount;
}

double VignettingLossK(const SimThermalCameraSettings& settings, int u, int v) {
  const double cx = settings.width_px / 2.0, cy = settings.height_px / 2.0;
  const double du = u + 0.5 - cx, dv = v + 0.5 - cy;
  return settings.vignetting_corner_loss_k * (du * du + dv * dv) / (cx * cx + cy * cy);
}

SimThermalCamera::SimThermalCamera(const World& world, const RayCaster& caster,
                                   std::function<Eigen::Isometry3d()> scanner_pose_world, std::uint64_t seed,
                                   SimThermalCameraSettings settings)
    : world_(world),
      caster_(caster),
      scanner_pose_world_(std::move(scanner_pose_world)),
      rng_(seed),
      settings_(std::move(settings)) {
  if (settings_.width_px <= 0 || settings_.height_px <= 0)
    throw std::invalid_argument("thermal camera: image size must be positive");
  if (world_.thermal.base_k.size() != world_.mesh.triangle_count())
    throw std::invalid_argument("thermal camera: the world's thermal field does not cover its mesh");
}

drivers::ThermalImage SimThermalCamera::Shoot(double pan_deg, double tilt_deg) {
  return ShootAt(scanner_pose_world_(), pan_deg, tilt_deg);
}

std::optional<drivers::ThermalImage> SimThermalCamera::ShootFlatTarget() {
  return ShootSimFlatTarget(settings_, FlatTargetSettings{}, rng_());
}

drivers::ThermalImage SimThermalCamera::ShootAt(const Eigen::Isometry3d& scanner_pose_world, double pan_deg,
                                                double tilt_deg) {
  drivers::ThermalImage image;
  image.width = settings_.width_px;
  image.height = settings_.height_px;
  image.pan_deg = pan_deg;
  image.tilt_deg = tilt_deg;
  image.intrinsics = NominalIntrinsics(settings_);
  image.true_pose_in_scanner = CameraPoseInScanner(settings_, pan_deg, tilt_deg);
  image.kelvin.resize(static_cast<std::size_t>(image.width) * image.height);
  const Eigen::Isometry3d camera_world = scanner_pose_world * *image.true_pose_in_scanner;
  const Eigen::Matrix3d rotation = camera_world.rotation();
  const Eigen::Vector3d origin = camera_world.translation();
  const drivers::CameraIntrinsics& k = image.intrinsics;
  const std::uint64_t noise_key = rng_();  // per shot; each pixel's noise is keyed by its index

  tbb::parallel_for(tbb::blocked_range<int>(0, image.height, 8), [&](const tbb::blocked_range<int>& rows) {
    std::vector<Eigen::Vector3f> directions(static_cast<std::size_t>(image.width));
    std::vector<BatchHit> hits(directions.size());
    for (int v = rows.begin(); v < rows.end(); ++v) {
      for (int u = 0; u < image.width; ++u) {
        const Eigen::Vector3d optical((u + 0.5 - k.cx_px) / k.fx_px, (v + 0.5 - k.cy_px) / k.fy_px, 1.0);
        directions[static_cast<std::size_t>(u)] = (rotation * optical.normalized()).cast<float>();
      }
      caster_.CastBatch(origin, directions.data(), directions.size(), settings_.max_range_m, hits.data());
      for (int u = 0; u < image.width; ++u) {
        const BatchHit& hit = hits[static_cast<std::size_t>(u)];
        const std::size_t pixel = static_cast<std::size_t>(v) * image.width + u;
        const double surface_k =
            hit.hit ? world_.thermal.TemperatureK(world_.mesh, hit.triangle,
                                                  origin + static_cast<double>(hit.distance_m) *
                                                               directions[static_cast<std::size_t>(u)].cast<double>())
                    : settings_.no_return_k;
        const double noise = settings_.noise_sigma_k * StandardNormal(noise_key, pixel);
        image.kelvin[pixel] = static_cast<float>(surface_k - VignettingLossK(settings_, u, v) + noise);
      }
    }
  });
  return image;
}

}  // namespace vantage::sim
