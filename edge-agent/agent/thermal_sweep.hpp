#pragma once

#include <vector>

#include "drivers/thermal_camera.hpp"
#include "vantage/v1/scan.pb.h"

namespace vantage::agent {

// MoPATD's 360° thermal sweep after each scan (58.3.2): m shots at pans 0, 360/m, … with the camera at one tilt.
struct ThermalSweepSettings {
  bool enabled = true;  // when the driver has a camera
  int shots = 10;       // m; MoPATD's FLIR A65 (45° wide) needs 8 for a full turn, 10 leave overlap for the fusion
  double tilt_deg = 0.0;
  // What each shot costs the robot: the head turns 360/m degrees and the camera settles (a few frames at 30 Hz) —
  // about 1 s for the scanner heads of MoPATD's class; the sweep's time is m times this.
  double seconds_per_shot_s = 1.0;
};

struct ThermalSweep {
  std::vector<v1::ThermalShot> shots;  // encoded (vantage/wire/thermal_shot_codec.hpp), in pan order
  double duration_s = 0.0;             // the robot's time for the sweep (settings × m)
  double wall_s = 0.0;                 // what the computer took (rendering, for a simulated camera)
  int dropped = 0;                     // frames the camera returned that could not be encoded (logged)
};

// Takes the sweep right after a scan of `scan_duration_s` (each shot's time_s counts from the scan's start) and
// encodes the images; a simulator's true camera pose travels with each shot.
ThermalSweep TakeThermalSweep(drivers::ThermalCamera& camera, const ThermalSweepSettings& settings,
                              double scan_duration_s);

// A calibration scan's flat-target shot (ThermalCamera::ShootFlatTarget), appended to the sweep's shots marked
// flat_target, `after_s` since the scan started; a camera without one adds nothing (logged).
void AddFlatTargetShot(drivers::ThermalCamera& camera, const ThermalSweepSettings& settings, double after_s,
                       ThermalSweep& sweep);

}  // namespace vantage::agent
