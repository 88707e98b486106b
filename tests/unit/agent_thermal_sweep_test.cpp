#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "agent/thermal_sweep.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage::agent {
namespace {

// A camera whose frame at pan p reads 290 + p/100 K everywhere, except that the frame at `broken_pan_deg` has a NaN
// pixel, as a real driver's dropped packet might give.
class UniformCamera final : public drivers::ThermalCamera {
 public:
  explicit UniformCamera(double broken_pan_deg) : broken_pan_deg_(broken_pan_deg) {}
  drivers::ThermalImage Shoot(double pan_deg, double tilt_deg) override {
    drivers::ThermalImage image;
    image.width = 6;
    image.height = 4;
    image.pan_deg = pan_deg;
    image.tilt_deg = tilt_deg;
    image.kelvin.assign(24, static_cast<float>(290.0 + pan_deg / 100.0));
    if (pan_deg == broken_pan_deg_) image.kelvin[7] = std::numeric_limits<float>::quiet_NaN();
    return image;
  }

 private:
  double broken_pan_deg_;
};

TEST(ThermalSweep, ShotsAtEvenPansTimedAfterTheScan) {
  UniformCamera camera(-1.0);
  ThermalSweepSettings settings;
  settings.shots = 8;
  settings.tilt_deg = -5.0;
  settings.seconds_per_shot_s = 1.5;
  const ThermalSweep sweep = TakeThermalSweep(camera, settings, 40.0);
  ASSERT_EQ(sweep.shots.size(), 8u);
  EXPECT_EQ(sweep.dropped, 0);
  EXPECT_DOUBLE_EQ(sweep.duration_s, 8 * 1.5);
  for (std::size_t k = 0; k < 8; ++k) {
    const thermal_model::ThermalShot shot = DecodeThermalShot(sweep.shots[k]);
    EXPECT_DOUBLE_EQ(shot.pan_deg, 45.0 * static_cast<double>(k));
    EXPECT_DOUBLE_EQ(shot.tilt_deg, -5.0);
    EXPECT_DOUBLE_EQ(shot.time_s, 40.0 + 1.5 * static_cast<double>(k + 1));
    EXPECT_NEAR(shot.At(3, 2), 290.0 + shot.pan_deg / 100.0, 0.006);
    EXPECT_FALSE(TruePoseInScanner(sweep.shots[k]).has_value());  // a real camera knows no ground truth
  }
}

TEST(ThermalSweep, ABadFrameIsDroppedAndTheOthersGoOut) {
  UniformCamera camera(90.0);
  ThermalSweepSettings settings;
  settings.shots = 4;
  const ThermalSweep sweep = TakeThermalSweep(camera, settings, 10.0);
  EXPECT_EQ(sweep.dropped, 1);
  ASSERT_EQ(sweep.shots.size(), 3u);
  EXPECT_DOUBLE_EQ(sweep.shots[0].pan_deg(), 0.0);
  EXPECT_DOUBLE_EQ(sweep.shots[1].pan_deg(), 180.0);
  EXPECT_DOUBLE_EQ(sweep.shots[2].pan_deg(), 270.0);
}

}  // namespace
}  // namespace vantage::agent
