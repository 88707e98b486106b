#include "sim/sim_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "drivers/base.hpp"

namespace vantage::sim {

std::vector<Eigen::Vector3f> SweepDirections(const drivers::ScanSettings& settings) {
  if (settings.horizontal_step_deg <= 0 || settings.vertical_step_deg <= 0 ||
      settings.fov_max_deg < settings.fov_min_deg) {
    throw std::invalid_argument("scan settings need positive steps and fov_min_deg <= fov_max_deg");
  }
  const int azimuths = static_cast<int>(std::lround(360.0 / settings.horizontal_step_deg));
  const int elevations =
      static_cast<int>(std::floor((settings.fov_max_deg - settings.fov_min_deg) / settings.vertical_step_deg + 1e-9)) +
      1;
  constexpr double kRad = std::numbers::pi / 180.0;
  std::vector<double> cos_el(elevations), sin_el(elevations);
  for (int e = 0; e < elevations; ++e) {
    const double elevation = (settings.fov_min_deg + e * settings.vertical_step_deg) * kRad;
    cos_el[e] = std::cos(elevation);
    sin_el[e] = std::sin(elevation);
  }
  std::vector<Eigen::Vector3f> directions;
  directions.reserve(static_cast<std::size_t>(azimuths) * elevations);
  for (int a = 0; a < azimuths; ++a) {
    const double azimuth = a * settings.horizontal_step_deg * kRad;
    const double ca = std::cos(azimuth), sa = std::sin(azimuth);
    for (int e = 0; e < elevations; ++e) {
      directions.emplace_back(static_cast<float>(cos_el[e] * ca), static_cast<float>(cos_el[e] * sa),
                              static_cast<float>(sin_el[e]));
    }
  }
  return directions;
}

SimScanner::SimScanner(const RayCaster& caster, std::function<Eigen::Isometry3d()> true_base_pose, std::uint64_t seed,
                       SimScannerSettings settings)
    : caster_(caster), true_base_pose_(std::move(true_base_pose)), rng_(seed), settings_(settings) {}

drivers::Scan SimScanner::Capture(const drivers::ScanSettings& settings) {
  return CaptureAt(drivers::ScannerPoseOnBase(true_base_pose_(), settings.scanner_height_m), settings);
}

drivers::Scan SimScanner::CaptureAt(const Eigen::Isometry3d& scanner_pose_world,
                                    const drivers::ScanSettings& settings) {
  const std::vector<Eigen::Vector3f> local = SweepDirections(settings);
  const Eigen::Matrix3f rotation = scanner_pose_world.rotation().cast<float>();
  std::vector<Eigen::Vector3f> world(local.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, local.size(), 16384),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i < range.end(); ++i) world[i] = rotation * local[i];
                    });
  const std::vector<RayHit> hits = caster_.CastFan(scanner_pose_world.translation(), world, settings.max_range_m);

  // Noise is drawn serially in sweep order, one value per returned point, so a seed gives the same scan bit for bit;
  // the rest of the per-point work is parallel.
  std::vector<std::size_t> returned;
  returned.reserve(hits.size());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (hits[i].hit && hits[i].distance_m >= settings.min_range_m) returned.push_back(i);
  }
  std::normal_distribution<double> noise(0.0, settings_.range_noise_sigma_m);
  std::vector<double> range_noise(returned.size());
  for (double& value : range_noise) value = noise(rng_);

  drivers::Scan scan;
  scan.true_pose_world = scanner_pose_world;
  scan.points.points.resize(returned.size());
  scan.points.intensities.resize(returned.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, returned.size(), 8192),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t j = range.begin(); j < range.end(); ++j) {
                        const std::size_t i = returned[j];
                        const RayHit& hit = hits[i];
                        const Eigen::Vector3d direction = local[i].cast<double>().normalized();
                        scan.points.points[j] = direction * (hit.distance_m + range_noise[j]);
                        // Lambertian return, weaker with distance.
                        const double incidence_cos = std::abs(hit.normal.dot(world[i].cast<double>().normalized()));
                        const double relative_range = hit.distance_m / settings_.intensity_falloff_m;
                        const double falloff = 1.0 / (1.0 + relative_range * relative_range);
                        scan.points.intensities[j] = static_cast<float>(std::clamp(incidence_cos * falloff, 0.0, 1.0));
                      }
                    });
  return scan;
}

}  // namespace vantage::sim
