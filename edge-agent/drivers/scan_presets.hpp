#pragma once

#include <stdexcept>
#include <string>

#include "drivers/scanner.hpp"

namespace vantage::drivers {

// The angular resolutions of a FARO Focus: full resolution is 40,960 steps per 360° (0.00879°); the presets are
// fractions of it. BIMBot scans at 1/16.
enum class ResolutionPreset { kOneThirtySecond, kOneSixteenth, kOneEighth, kOneQuarter };

inline constexpr double kFullResolutionStepDeg = 360.0 / 40960.0;

// 1/32: 0.28125°, 1/16: 0.140625°, 1/8: 0.0703125°, 1/4: 0.03515625° (horizontal and vertical alike).
inline double PresetStepDeg(ResolutionPreset preset) {
  switch (preset) {
    case ResolutionPreset::kOneThirtySecond:
      return 32 * kFullResolutionStepDeg;
    case ResolutionPreset::kOneSixteenth:
      return 16 * kFullResolutionStepDeg;
    case ResolutionPreset::kOneEighth:
      return 8 * kFullResolutionStepDeg;
    case ResolutionPreset::kOneQuarter:
      return 4 * kFullResolutionStepDeg;
  }
  return 16 * kFullResolutionStepDeg;
}

inline const char* PresetName(ResolutionPreset preset) {
  switch (preset) {
    case ResolutionPreset::kOneThirtySecond:
      return "1/32";
    case ResolutionPreset::kOneSixteenth:
      return "1/16";
    case ResolutionPreset::kOneEighth:
      return "1/8";
    case ResolutionPreset::kOneQuarter:
      return "1/4";
  }
  return "1/16";
}

// Throws std::invalid_argument for anything but "1/32", "1/16", "1/8", "1/4".
inline ResolutionPreset ParsePreset(const std::string& name) {
  for (ResolutionPreset preset : {ResolutionPreset::kOneThirtySecond, ResolutionPreset::kOneSixteenth,
                                  ResolutionPreset::kOneEighth, ResolutionPreset::kOneQuarter}) {
    if (name == PresetName(preset)) return preset;
  }
  throw std::invalid_argument("unknown resolution preset '" + name + "' (known: 1/32, 1/16, 1/8, 1/4)");
}

inline ScanSettings WithPreset(ScanSettings settings, ResolutionPreset preset) {
  settings.horizontal_step_deg = settings.vertical_step_deg = PresetStepDeg(preset);
  return settings;
}

// How long the scanner takes for a sweep, without colour. BIMBot gives 30 s at 1/32 and about 3 min at 1/8; a fixed
// part (spin-up, mirror start) plus a part proportional to the number of points fits both: 20 s + 10 s per point
// count of a 1/32 sweep, so 60 s at 1/16. A narrower vertical field of view does not make a FARO faster (the mirror
// spins the full circle), so only the steps count.
inline double ScanDurationS(const ScanSettings& settings) {
  constexpr double kFixedS = 20.0, kPerOneThirtySecondSweepS = 10.0;
  const double step = PresetStepDeg(ResolutionPreset::kOneThirtySecond);
  return kFixedS +
         kPerOneThirtySecondSweepS * (step / settings.horizontal_step_deg) * (step / settings.vertical_step_deg);
}

}  // namespace vantage::drivers
