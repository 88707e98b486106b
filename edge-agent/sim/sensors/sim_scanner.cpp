#include "sim/sensors/sim_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "drivers/base.hpp"
#include "drivers/scan_presets.hpp"
#include "sim/sensors/huge_pages.hpp"
#include "sim/sensors/keyed_noise.hpp"

namespace vantage::sim {

SimScanner::SimScanner(const RayCaster& caster, std::function<Eigen::Isometry3d()> true_base_pose, std::uint64_t seed,
                       SimScannerSettings settings)
    : caster_(caster), true_base_pose_(std::move(true_base_pose)), rng_(seed), settings_(settings) {}

drivers::Scan SimScanner::Capture(const drivers::ScanSettings& settings) {
  return CaptureAt(drivers::ScannerPoseOnBase(true_base_pose_(), settings.scanner_height_m), settings);
}

drivers::Scan SimScanner::CaptureAt(const Eigen::Isometry3d& scanner_pose_world,
                                    const drivers::ScanSettings& settings) {
  const SweepGrid grid = MakeSweepGrid(settings);
  const Eigen::Matrix3d rotation = scanner_pose_world.rotation();
  const Eigen::Vector3d origin = scanner_pose_world.translation();
  const std::vector<SurfaceClass>& classes = caster_.classes();
  const std::vector<Eigen::Vector3d>& normals = caster_.unit_normals();
  const std::vector<float>& surface_reflectance = caster_.reflectance();
  // One draw from the seeded stream per scan keys the noise of all its rays: ray i's noise depends on the key and i
  // only, so blocks can run on any thread in any order and the scan is still the same bit for bit.
  const std::uint64_t noise_key = rng_();

  // Blocks of whole vertical profiles, so a block's rays are its profiles' elevations in order.
  constexpr std::size_t kRaysPerBlock = 4096;
  const std::size_t elevations = grid.elevations();
  const std::size_t profiles_per_block = std::max<std::size_t>(1, kRaysPerBlock / elevations);
  const std::size_t blocks = (grid.azimuths() + profiles_per_block - 1) / profiles_per_block;
  const auto block_azimuths = [&](std::size_t block) {
    const std::size_t first = block * profiles_per_block;
    return std::pair(first, std::min(first + profiles_per_block, grid.azimuths()));
  };
  const auto kept = [&](const BatchHit& hit) { return hit.hit && hit.distance_m >= settings.min_range_m; };

  // Pass 1 casts every ray and counts the points each block keeps; pass 2 writes the points straight into the scan at
  // their block's offset. Nothing per ray is stored but a 12-byte hit.
  if (hits_capacity_ < grid.size()) {
    // Left uninitialised: pass 1 writes every hit, on whichever thread casts its block.
    hits_ = std::make_unique_for_overwrite<BatchHit[]>(grid.size());
    hits_capacity_ = grid.size();
    AdviseHugePages(hits_.get(), grid.size() * sizeof(BatchHit));
  }
  std::vector<std::size_t> offsets(blocks + 1, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<Eigen::Vector3f> directions(profiles_per_block * elevations);
    for (std::size_t block = range.begin(); block < range.end(); ++block) {
      const auto [first, last] = block_azimuths(block);
      std::size_t k = 0;
      for (std::size_t a = first; a < last; ++a) {
        for (std::size_t e = 0; e < elevations; ++e) directions[k++] = (rotation * grid.Direction(a, e)).cast<float>();
      }
      BatchHit* hits = hits_.get() + first * elevations;
      caster_.CastBatch(origin, directions.data(), k, settings.max_range_m, hits);
      offsets[block + 1] = static_cast<std::size_t>(std::count_if(hits, hits + k, kept));
    }
  });
  for (std::size_t block = 0; block < blocks; ++block) offsets[block + 1] += offsets[block];

  drivers::Scan scan;
  scan.true_pose_world = scanner_pose_world;
  scan.duration_s = drivers::ScanDurationS(settings);
  const std::size_t point_count = offsets[blocks];
  scan.points.points.reserve(point_count);
  scan.points.intensities.reserve(point_count);
  AdviseHugePages(scan.points.points.data(), point_count * sizeof(Eigen::Vector3d));
  AdviseHugePages(scan.points.intensities.data(), point_count * sizeof(float));
  scan.points.points.resize(point_count);
  scan.points.intensities.resize(point_count);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t block = range.begin(); block < range.end(); ++block) {
      const auto [first, last] = block_azimuths(block);
      std::size_t out = offsets[block];
      std::uint64_t noise_pair_index = ~std::uint64_t{0};
      NormalPair noise_pair{0.0, 0.0};
      for (std::size_t a = first; a < last; ++a) {
        for (std::size_t e = 0; e < elevations; ++e) {
          const std::size_t ray = a * elevations + e;
          const BatchHit& hit = hits_[ray];
          if (!kept(hit)) continue;
          const Eigen::Vector3d local = grid.Direction(a, e);
          // Neighbouring rays share a Box–Muller pair: half the logarithms and sines.
          if (ray / 2 != noise_pair_index) {
            noise_pair_index = ray / 2;
            noise_pair = StandardNormalPair(noise_key, noise_pair_index);
          }
          const double noise = settings_.range_noise_sigma_m * (ray % 2 == 0 ? noise_pair.first : noise_pair.second);
          scan.points.points[out] = local * (hit.distance_m + noise);
          // Lambertian return, weaker with distance.
          const double incidence_cos = std::abs(normals[hit.triangle].dot(rotation * local));
          const double relative_range = hit.distance_m / settings_.intensity_falloff_m;
          const double falloff = 1.0 / (1.0 + relative_range * relative_range);
          const double reflectance = hit.triangle < surface_reflectance.size() && surface_reflectance[hit.triangle] >= 0
                                         ? surface_reflectance[hit.triangle]
                                         : settings_.reflectance[static_cast<int>(classes[hit.triangle])];
          scan.points.intensities[out] =
              static_cast<float>(std::clamp(reflectance * incidence_cos * falloff, 0.0, 1.0));
          ++out;
        }
      }
    }
  });
  return scan;
}

}  // namespace vantage::sim
