#include "sim/sim_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "drivers/base.hpp"
#include "drivers/scan_presets.hpp"

namespace vantage::sim {
namespace {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A standard normal value that depends on (key, index) only: Box–Muller on two hashed uniforms in (0, 1).
double StandardNormal(std::uint64_t key, std::uint64_t index) {
  const std::uint64_t a = SplitMix64(key ^ SplitMix64(2 * index)), b = SplitMix64(key ^ SplitMix64(2 * index + 1));
  const double u1 = (static_cast<double>(a >> 11) + 0.5) * 0x1.0p-53, u2 = static_cast<double>(b >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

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
  const Eigen::Vector3d origin = scanner_pose_world.translation();
  const std::vector<SurfaceClass>& classes = caster_.classes();
  // One draw from the seeded stream per scan keys the noise of all its rays: ray i's noise depends on the key and i
  // only, so blocks can run on any thread in any order and the scan is still the same bit for bit.
  const std::uint64_t noise_key = rng_();

  // Blocks of the sweep are cast and turned into points independently, then joined in sweep order.
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (local.size() + kBlock - 1) / kBlock;
  struct BlockPoints {
    std::vector<Eigen::Vector3d> points;
    std::vector<float> intensities;
  };
  std::vector<BlockPoints> block_points(blocks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<Eigen::Vector3f> world(kBlock);
    std::vector<RayHit> hits(kBlock);
    for (std::size_t block = range.begin(); block < range.end(); ++block) {
      const std::size_t begin = block * kBlock, count = std::min(kBlock, local.size() - begin);
      for (std::size_t k = 0; k < count; ++k) world[k] = rotation * local[begin + k];
      caster_.CastSerial(origin, world.data(), count, settings.max_range_m, hits.data());
      BlockPoints& out = block_points[block];
      out.points.reserve(count);
      out.intensities.reserve(count);
      for (std::size_t k = 0; k < count; ++k) {
        const RayHit& hit = hits[k];
        if (!hit.hit || hit.distance_m < settings.min_range_m) continue;
        const double noise = settings_.range_noise_sigma_m * StandardNormal(noise_key, begin + k);
        out.points.push_back(local[begin + k].cast<double>().normalized() * (hit.distance_m + noise));
        // Lambertian return, weaker with distance.
        const double incidence_cos = std::abs(hit.normal.dot(world[k].cast<double>().normalized()));
        const double relative_range = hit.distance_m / settings_.intensity_falloff_m;
        const double falloff = 1.0 / (1.0 + relative_range * relative_range);
        const double reflectance = settings_.reflectance[static_cast<int>(classes[hit.triangle])];
        out.intensities.push_back(static_cast<float>(std::clamp(reflectance * incidence_cos * falloff, 0.0, 1.0)));
      }
    }
  });

  drivers::Scan scan;
  scan.true_pose_world = scanner_pose_world;
  scan.duration_s = drivers::ScanDurationS(settings);
  std::vector<std::size_t> offsets(blocks + 1, 0);
  for (std::size_t block = 0; block < blocks; ++block)
    offsets[block + 1] = offsets[block] + block_points[block].points.size();
  scan.points.points.resize(offsets[blocks]);
  scan.points.intensities.resize(offsets[blocks]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 16), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t block = range.begin(); block < range.end(); ++block) {
      std::copy(block_points[block].points.begin(), block_points[block].points.end(),
                scan.points.points.begin() + static_cast<std::ptrdiff_t>(offsets[block]));
      std::copy(block_points[block].intensities.begin(), block_points[block].intensities.end(),
                scan.points.intensities.begin() + static_cast<std::ptrdiff_t>(offsets[block]));
    }
  });
  return scan;
}

}  // namespace vantage::sim
