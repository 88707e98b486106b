#pragma once

#include <optional>
#include <string>

#include "vantage/thermal_model/thermal_shot.hpp"

namespace vantage::thermal_model {

struct VignettingSettings {
  int terms = 2;  // coefficients of r², r⁴, …
  // Pixels further than this from the flat target's robust fit (a reflection, a stray object) are dropped and the
  // fit repeated.
  double outlier_k = 2.0;
  int sample_step_px = 2;  // every second pixel each way: the fit is over-determined by orders of magnitude anyway

  std::optional<std::string> Validate() const;
};

// MoPATD's vignetting correction (58.3.2): a shot of a flat target at one uniform temperature reads lower towards the
// corners; a least-squares fit of T(u, v) = T₀ − Σ cᵢ r^(2i) over its pixels (r from the image centre over the
// half-diagonal) gives the loss coefficients cᵢ. Throws std::invalid_argument for an empty shot or invalid settings.
VignettingModel EstimateVignetting(const ThermalShot& flat_target, const VignettingSettings& settings = {});

// Adds the model's loss back to every pixel of the shot.
void CorrectVignetting(ThermalShot& shot, const VignettingModel& model);

}  // namespace vantage::thermal_model
