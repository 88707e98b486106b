#pragma once

#include <cstdint>
#include <functional>
#include <random>

#include <Eigen/Geometry>

#include "drivers/lidar.hpp"
#include "sim/sensors/ray_caster.hpp"

namespace vantage::sim {

// A Velodyne VLP-16: 16 beams from −15° to 15° (2° apart), 1800 columns per turn (0.2°) at 10 Hz, ≈ 100 m range,
// 3 cm range noise (the data sheet's accuracy as a sigma).
struct SimLidarSettings {
  int beams = 16;
  double lowest_elevation_deg = -15.0;
  double highest_elevation_deg = 15.0;
  int columns = 1800;
  double rate_hz = 10.0;
  double min_range_m = 0.5;
  double max_range_m = 100.0;
  double range_noise_sigma_m = 0.03;
};

// The elevation of a beam, degrees.
double BeamElevationDeg(const SimLidarSettings& settings, int beam);

// A ray-cast spinning lidar on a moving base. Revolutions follow each other from time 0; each column is cast from the
// sensor's true pose at its firing time (`true_sensor_pose_at`, e.g. the base's timeline with the mount on top).
// The same seed gives the same frames bit for bit, however many threads cast them.
class SimLidar : public drivers::SpinningLidar {
 public:
  SimLidar(const RayCaster& caster, std::function<Eigen::Isometry3d(double time_s)> true_sensor_pose_at,
           std::uint64_t seed, SimLidarSettings settings = {});

  drivers::LidarFrame NextFrame() override;
  std::vector<drivers::LidarFrame> FramesUntil(double time_s) override;

 private:
  const RayCaster& caster_;
  std::function<Eigen::Isometry3d(double)> true_sensor_pose_at_;
  std::mt19937_64 rng_;
  SimLidarSettings settings_;
  std::uint64_t next_frame_ = 0;
};

}  // namespace vantage::sim
