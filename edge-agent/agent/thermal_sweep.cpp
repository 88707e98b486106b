#include "agent/thermal_sweep.hpp"

#include <chrono>

#include <spdlog/spdlog.h>

#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage::agent {

ThermalSweep TakeThermalSweep(drivers::ThermalCamera& camera, const ThermalSweepSettings& settings,
                              double scan_duration_s) {
  const auto start = std::chrono::steady_clock::now();
  ThermalSweep sweep;
  const std::vector<drivers::ThermalImage> images = camera.Sweep(settings.shots, settings.tilt_deg);
  for (std::size_t k = 0; k < images.size(); ++k) {
    const drivers::ThermalImage& image = images[k];
    thermal_model::ThermalShot shot;
    shot.width_px = image.width;
    shot.height_px = image.height;
    shot.pan_deg = image.pan_deg;
    shot.tilt_deg = image.tilt_deg;
    // The head turns to the shot's pan and settles, then the frame is taken.
    shot.time_s = image.time_s.value_or(scan_duration_s + static_cast<double>(k + 1) * settings.seconds_per_shot_s);
    shot.kelvin = image.kelvin;
    try {
      sweep.shots.push_back(EncodeThermalShot(shot, image.true_pose_in_scanner));
    } catch (const CodecError& error) {
      // A driver's bad frame (wrong size, NaN pixels) must not stop the scan; the others still go out.
      spdlog::warn("event=thermal_shot_dropped pan_deg={} reason=\"{}\"", image.pan_deg, error.what());
      ++sweep.dropped;
    }
  }
  sweep.duration_s = static_cast<double>(images.size()) * settings.seconds_per_shot_s;
  sweep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sweep;
}

void AddFlatTargetShot(drivers::ThermalCamera& camera, const ThermalSweepSettings& settings, double after_s,
                       ThermalSweep& sweep) {
  const auto start = std::chrono::steady_clock::now();
  const std::optional<drivers::ThermalImage> image = camera.ShootFlatTarget();
  if (!image) {
    spdlog::warn(
        "event=flat_target_unavailable reason=\"this camera takes no flat-target shot; the calibration will "
        "have no vignetting model\"");
    return;
  }
  thermal_model::ThermalShot shot;
  shot.width_px = image->width;
  shot.height_px = image->height;
  shot.pan_deg = image->pan_deg;
  shot.tilt_deg = image->tilt_deg;
  shot.time_s = image->time_s.value_or(after_s + settings.seconds_per_shot_s);
  shot.kelvin = image->kelvin;
  try {
    v1::ThermalShot encoded = EncodeThermalShot(shot);  // no pose: it does not view the scene
    encoded.set_flat_target(true);
    sweep.shots.push_back(std::move(encoded));
    sweep.duration_s += settings.seconds_per_shot_s;
  } catch (const CodecError& error) {
    spdlog::warn("event=thermal_shot_dropped flat_target=true reason=\"{}\"", error.what());
    ++sweep.dropped;
  }
  sweep.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace vantage::agent
