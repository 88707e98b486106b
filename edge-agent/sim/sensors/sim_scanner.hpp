#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>

#include "drivers/scanner.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sweep.hpp"

namespace vantage::sim {

struct SimScannerSettings {
  double range_noise_sigma_m = 0.001;  // FARO Focus-class ranging noise
  double intensity_falloff_m = 30.0;   // range at which the returned intensity halves
  // Diffuse reflectance at the laser's wavelength per class (SurfaceClass order): plaster and ceiling tiles bright,
  // floors darker, glass returns little.
  std::array<double, kSurfaceClassCount> reflectance = {0.75, 0.45, 0.8, 0.6, 0.6, 0.5, 0.1, 0.7, 0.5, 0.45};
};

// A ray-cast terrestrial laser scanner. The scan pose comes from the base's true pose (through `true_base_pose`)
// and the mast height of the scan settings. Intensity is reflectance × cos(incidence) × a range falloff, clamped to
// [0, 1], with the reflectance of the triangle's class unless the mesh gives the triangle its own; the scan's
// duration is the FARO's for its steps (scan_presets.hpp). The same seed gives the same scans bit for bit, however
// many threads cast the rays.
class SimScanner : public drivers::Scanner {
 public:
  SimScanner(const RayCaster& caster, std::function<Eigen::Isometry3d()> true_base_pose, std::uint64_t seed,
             SimScannerSettings settings = {});

  drivers::Scan Capture(const drivers::ScanSettings& settings) override;
  // Scans from a given scanner pose in the world frame.
  drivers::Scan CaptureAt(const Eigen::Isometry3d& scanner_pose_world, const drivers::ScanSettings& settings);

 private:
  const RayCaster& caster_;
  std::function<Eigen::Isometry3d()> true_base_pose_;
  std::mt19937_64 rng_;
  SimScannerSettings settings_;
  // The hits of the last sweep, kept so the next sweep at the same resolution reuses the memory instead of
  // faulting in fresh pages (which costs more than the ray casting).
  std::unique_ptr<BatchHit[]> hits_;
  std::size_t hits_capacity_ = 0;
};

}  // namespace vantage::sim
