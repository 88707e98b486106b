#include "sim/sensors/sim_lidar.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "sim/sensors/keyed_noise.hpp"

namespace vantage::sim {

double BeamElevationDeg(const SimLidarSettings& settings, int beam) {
  if (settings.beams == 1) return settings.lowest_elevation_deg;
  return settings.lowest_elevation_deg +
         (settings.highest_elevation_deg - settings.lowest_elevation_deg) * beam / (settings.beams - 1);
}

SimLidar::SimLidar(const RayCaster& caster, std::function<Eigen::Isometry3d(double time_s)> true_sensor_pose_at,
                   std::uint64_t seed, SimLidarSettings settings)
    : caster_(caster), true_sensor_pose_at_(std::move(true_sensor_pose_at)), rng_(seed), settings_(settings) {
  if (settings_.beams <= 0 || settings_.columns <= 0 || settings_.rate_hz <= 0)
    throw std::invalid_argument("lidar: beams, columns and rate must be positive");
}

drivers::LidarFrame SimLidar::NextFrame() {
  const int beams = settings_.beams, columns = settings_.columns;
  drivers::LidarFrame frame;
  frame.duration_s = 1.0 / settings_.rate_hz;
  frame.time_s = static_cast<double>(next_frame_++) * frame.duration_s;
  frame.beams = beams;
  frame.columns = columns;
  frame.true_pose_world = true_sensor_pose_at_(frame.time_s);
  const std::uint64_t noise_key = rng_();  // per frame; each return's noise is keyed by its index

  constexpr double kRad = std::numbers::pi / 180.0;
  std::vector<double> cos_el(beams), sin_el(beams);
  for (int b = 0; b < beams; ++b) {
    cos_el[b] = std::cos(BeamElevationDeg(settings_, b) * kRad);
    sin_el[b] = std::sin(BeamElevationDeg(settings_, b) * kRad);
  }
  // Cast column by column (each from its own pose), keeping a range per return; misses and near returns get 0.
  std::vector<float> ranges(static_cast<std::size_t>(beams) * columns, 0.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, columns, 64), [&](const tbb::blocked_range<int>& range) {
    std::vector<Eigen::Vector3f> directions(beams);
    std::vector<BatchHit> hits(beams);
    for (int c = range.begin(); c < range.end(); ++c) {
      const Eigen::Isometry3d pose = true_sensor_pose_at_(frame.time_s + frame.duration_s * c / columns);
      const double azimuth = 2 * std::numbers::pi * c / columns;
      const double ca = std::cos(azimuth), sa = std::sin(azimuth);
      for (int b = 0; b < beams; ++b)
        directions[b] = (pose.linear() * Eigen::Vector3d(cos_el[b] * ca, cos_el[b] * sa, sin_el[b])).cast<float>();
      caster_.CastBatch(pose.translation(), directions.data(), directions.size(), settings_.max_range_m, hits.data());
      for (int b = 0; b < beams; ++b) {
        if (!hits[b].hit || hits[b].distance_m < settings_.min_range_m) continue;
        const std::size_t index = static_cast<std::size_t>(c) * beams + b;
        ranges[index] =
            hits[b].distance_m + static_cast<float>(settings_.range_noise_sigma_m * StandardNormal(noise_key, index));
      }
    }
  });
  for (int c = 0; c < columns; ++c) {
    const double azimuth = 2 * std::numbers::pi * c / columns;
    const double ca = std::cos(azimuth), sa = std::sin(azimuth);
    for (int b = 0; b < beams; ++b) {
      const float range = ranges[static_cast<std::size_t>(c) * beams + b];
      if (range <= 0.0f) continue;
      frame.points.points.push_back(static_cast<double>(range) *
                                    Eigen::Vector3d(cos_el[b] * ca, cos_el[b] * sa, sin_el[b]));
      frame.rings.push_back(static_cast<std::uint16_t>(b));
      frame.columns_of_points.push_back(static_cast<std::uint16_t>(c));
    }
  }
  return frame;
}

std::vector<drivers::LidarFrame> SimLidar::FramesUntil(double time_s) {
  std::vector<drivers::LidarFrame> frames;
  while (static_cast<double>(next_frame_ + 1) / settings_.rate_hz <= time_s + 1e-12) frames.push_back(NextFrame());
  return frames;
}

}  // namespace vantage::sim
