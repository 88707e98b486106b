// Vignetting from a flat uniform target (MoPATD 58.3.2): the simulator's camera shoots a large plate at one
// temperature; the radial loss fitted from that shot must be the loss the simulator applied.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/world.hpp"
#include "thermal_calibration_scene.hpp"
#include "vantage/thermal_model/vignetting_estimation.hpp"

namespace vantage::thermal_model {
namespace {

constexpr double kPlateK = 295.0;

// A 6 × 6 m plate 1.5 m in front of the scanner (it fills the camera's view), optionally with a small warm object
// stuck on it that the fit must ignore.
sim::World FlatTarget(bool with_warm_object) {
  sim::World world;
  world.name = "flat_target";
  world.mesh.vertices = {{1.5, -3, -3}, {1.5, 3, -3}, {1.5, 3, 3}, {1.5, -3, 3}};
  world.mesh.triangles = {{0, 2, 1}, {0, 3, 2}};  // facing −x, towards the scanner
  world.mesh.classes = {sim::SurfaceClass::kWall, sim::SurfaceClass::kWall};
  world.thermal = sim::UniformThermalField(world.mesh, kPlateK);
  if (with_warm_object) testing::AddBox(world, {1.3, 0.20, 0.20}, {1.5, 0.35, 0.35}, kPlateK + 12.0);
  return world;
}

ThermalShot ShootPlate(const sim::World& world, const sim::SimThermalCameraSettings& settings) {
  const sim::RayCaster caster(world.mesh);
  sim::SimThermalCamera camera(
      world, caster, [] { return Eigen::Isometry3d::Identity(); }, 5, settings);
  return testing::ToShot(camera.Shoot(0.0, 0.0));
}

// The largest difference between the fitted and the simulated loss over the whole image, kelvin.
double WorstLossErrorK(const VignettingModel& model, const sim::SimThermalCameraSettings& settings) {
  double worst = 0.0;
  for (int v = 0; v < settings.height_px; v += 4) {
    for (int u = 0; u < settings.width_px; u += 4)
      worst = std::max(worst, std::abs(model.LossK(u + 0.5, v + 0.5) - sim::VignettingLossK(settings, u, v)));
  }
  return worst;
}

TEST(ThermalVignettingFlat, TheFittedLossIsTheSimulatedOne) {
  for (const double corner_loss_k : {1.5, 3.0, 0.0}) {
    sim::SimThermalCameraSettings settings;
    settings.vignetting_corner_loss_k = corner_loss_k;
    const VignettingModel model = EstimateVignetting(ShootPlate(FlatTarget(false), settings));
    ASSERT_EQ(model.coefficients_k.size(), 2u);
    const double worst_k = WorstLossErrorK(model, settings);
    std::printf("corner loss %.1f K: fitted r² %.3f K, r⁴ %.3f K, worst loss error %.3f K (noise σ %.1f K)\n",
                corner_loss_k, model.coefficients_k[0], model.coefficients_k[1], worst_k, settings.noise_sigma_k);
    EXPECT_LT(worst_k, 0.05);
    EXPECT_NEAR(model.LossK(0.5, 0.5), sim::VignettingLossK(settings, 0, 0), 0.05) << "a corner";
    EXPECT_NEAR(model.LossK(settings.width_px / 2.0, settings.height_px / 2.0), 0.0, 0.02) << "the centre";
  }
}

// The robot's own flat-target shot (SimThermalCamera::ShootFlatTarget, what a calibration mission uploads): the
// camera with its mount offset and error in front of a uniform plate; its fit is the simulated loss too.
TEST(ThermalVignettingFlat, TheCamerasFlatTargetShotGivesTheSimulatedLoss) {
  const sim::World room = sim::MakeWorld("narrow", 1);
  const sim::RayCaster caster(room.mesh);
  for (const double corner_loss_k : {1.5, -2.0}) {
    sim::SimThermalCameraSettings settings;
    settings.vignetting_corner_loss_k = corner_loss_k;
    sim::SimThermalCamera camera(
        room, caster, [] { return Eigen::Isometry3d::Identity(); }, 3, settings);
    const std::optional<drivers::ThermalImage> image = camera.ShootFlatTarget();
    ASSERT_TRUE(image.has_value());
    const VignettingModel model = EstimateVignetting(testing::ToShot(*image));
    const double worst_k = WorstLossErrorK(model, settings);
    std::printf("flat-target shot, corner loss %.1f K: worst loss error %.3f K\n", corner_loss_k, worst_k);
    EXPECT_LT(worst_k, 0.05);
  }
}

TEST(ThermalVignettingFlat, AWarmObjectOnTheTargetDoesNotBendTheFit) {
  const sim::SimThermalCameraSettings settings;
  const ThermalShot shot = ShootPlate(FlatTarget(true), settings);
  // The object is in the view (so the robust pass has something to drop).
  int warm_pixels = 0;
  for (const float kelvin : shot.kelvin) warm_pixels += kelvin > kPlateK + 6.0;
  ASSERT_GT(warm_pixels, 500);
  const VignettingModel model = EstimateVignetting(shot);
  EXPECT_LT(WorstLossErrorK(model, settings), 0.06);
}

TEST(ThermalVignettingFlat, CorrectionFlattensTheShot) {
  const sim::SimThermalCameraSettings settings;
  ThermalShot shot = ShootPlate(FlatTarget(false), settings);
  const VignettingModel model = EstimateVignetting(shot);
  CorrectVignetting(shot, model);
  // Mean of 20 × 20 px patches at the centre and each corner: all at the plate's temperature.
  const auto patch_mean = [&](int u0, int v0) {
    double sum = 0;
    for (int v = v0; v < v0 + 20; ++v) {
      for (int u = u0; u < u0 + 20; ++u) sum += shot.At(u, v);
    }
    return sum / 400.0;
  };
  const int w = settings.width_px, h = settings.height_px;
  for (const auto& [u, v] : {std::pair{w / 2 - 10, h / 2 - 10}, std::pair{0, 0}, std::pair{w - 20, 0},
                             std::pair{0, h - 20}, std::pair{w - 20, h - 20}})
    EXPECT_NEAR(patch_mean(u, v), kPlateK, 0.1) << "patch at " << u << ", " << v;
}

TEST(ThermalVignettingFlat, BadInputIsRefused) {
  ThermalShot empty;
  EXPECT_THROW(EstimateVignetting(empty), std::invalid_argument);
  ThermalShot mismatched;
  mismatched.width_px = 4;
  mismatched.height_px = 4;
  mismatched.kelvin.assign(15, 290.0f);
  EXPECT_THROW(EstimateVignetting(mismatched), std::invalid_argument);
  VignettingSettings settings;
  settings.terms = 0;
  ASSERT_TRUE(settings.Validate().has_value());
  EXPECT_NE(settings.Validate()->find("terms"), std::string::npos);
}

}  // namespace
}  // namespace vantage::thermal_model
