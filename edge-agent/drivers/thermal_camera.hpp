#pragma once

#include <vector>

namespace vantage::drivers {

// One radiometric image: temperatures in kelvin, row-major.
struct ThermalImage {
  int width = 0;
  int height = 0;
  double pan_deg = 0.0;
  double tilt_deg = 0.0;
  std::vector<float> kelvin;
};

// A FLIR A65-class camera on the scanner's pan axis (interface only: the simulator does not provide one yet).
class ThermalCamera {
 public:
  virtual ~ThermalCamera() = default;
  virtual ThermalImage Shoot(double pan_deg, double tilt_deg) = 0;
};

}  // namespace vantage::drivers
