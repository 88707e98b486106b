#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sim/mesh_io/mesh_file.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/mesh_world.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kZeroCelsiusK = 273.15;

// A 6 × 4 × 3 m room (x 0..6, y 0..4, z 0..3) as OBJ, one group per class, faces seen from inside.
const char* kRoomObj = R"obj(v 0 0 0
v 6 0 0
v 6 4 0
v 0 4 0
v 0 0 3
v 6 0 3
v 6 4 3
v 0 4 3
g floor
f 1 2 3 4
g ceiling
f 5 8 7 6
g wall
f 1 5 6 2
f 2 6 7 3
f 3 7 8 4
f 4 8 5 1
)obj";

// A thermal bridge of 1 m (along y, the wall's horizontal) × 0.3 m (up) at −4 K on the x = 6 wall, and a warm
// 0.8 m (along x) × 0.4 m (along y) patch at +15 K on the floor.
const char* kThermalSideFile = R"json({"thermal": {
  "ambient_c": 20.0,
  "by_class": {"wall": 19.0, "floor": 18.5},
  "patches": [
    {"centre": [6.0, 2.0, 1.5], "normal": [-1, 0, 0], "size_m": [1.0, 0.3], "delta_k": -4.0},
    {"centre": [2.0, 1.0, 0.0], "normal": [0, 0, 1], "size_m": [0.8, 0.4], "delta_k": 15.0}
  ]}})json";

class ThermalPatchesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vantage_thermal_patches_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    obj_ = (dir_ / "room.obj").string();
    std::ofstream(obj_) << kRoomObj;
  }
  void TearDown() override { fs::remove_all(dir_); }

  World LoadWith(const std::string& side_file) const {
    std::ofstream(obj_ + ".json") << side_file;
    return LoadMeshWorld(obj_);
  }
  std::string ErrorLoadingWith(const std::string& side_file) const {
    try {
      LoadWith(side_file);
    } catch (const MeshFileError& error) {
      return error.what();
    }
    return "";
  }

  fs::path dir_;
  std::string obj_;
};

// The simulator's true temperature where a ray from the room's centre meets the surface at `target`.
double TrueTemperatureK(const World& world, const RayCaster& caster, const Eigen::Vector3d& target) {
  const Eigen::Vector3d eye(3.0, 2.0, 1.5);
  const Eigen::Vector3d direction = (target - eye).normalized();
  const RayHit hit = caster.Cast(eye, direction, 100.0);
  EXPECT_TRUE(hit.hit);
  const Eigen::Vector3d point = eye + hit.distance_m * direction;
  EXPECT_LT((point - target).norm(), 1e-6);
  return world.thermal.TemperatureK(world.mesh, hit.triangle, point);
}

TEST_F(ThermalPatchesTest, TrueTemperaturesInsideAndOutsidePatchesAreWhatTheSideFileSays) {
  const World world = LoadWith(kThermalSideFile);
  const RayCaster caster(world.mesh);
  const double wall_k = 19.0 + kZeroCelsiusK, floor_k = 18.5 + kZeroCelsiusK, ceiling_k = 20.0 + kZeroCelsiusK;

  // The wall patch: w = 1 m along y (z × normal), h = 0.3 m along z.
  EXPECT_NEAR(TrueTemperatureK(world, caster, {6.0, 2.0, 1.5}), wall_k - 4.0, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {6.0, 2.48, 1.5}), wall_k - 4.0, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {6.0, 1.52, 1.63}), wall_k - 4.0, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {6.0, 2.52, 1.5}), wall_k, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {6.0, 2.0, 1.67}), wall_k, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {6.0, 2.0, 1.33}), wall_k, 1e-4);
  // The same spot on the facing wall is not on the patch's surface.
  EXPECT_NEAR(TrueTemperatureK(world, caster, {0.0, 2.0, 1.5}), wall_k, 1e-4);

  // The floor patch: w = 0.8 m along x (the world's x on a horizontal patch), h = 0.4 m along y.
  EXPECT_NEAR(TrueTemperatureK(world, caster, {2.38, 1.0, 0.0}), floor_k + 15.0, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {2.0, 1.18, 0.0}), floor_k + 15.0, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {2.42, 1.0, 0.0}), floor_k, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {2.0, 1.22, 0.0}), floor_k, 1e-4);
  // Directly above it the ceiling keeps the ambient temperature (no by_class entry).
  EXPECT_NEAR(TrueTemperatureK(world, caster, {2.0, 1.0, 3.0}), ceiling_k, 1e-4);

  ASSERT_EQ(world.thermal.patches.size(), 2u);
  EXPECT_NEAR(world.thermal.patches[0].AreaM2(), 0.3, 1e-12);
}

TEST_F(ThermalPatchesTest, TheSimulatedCameraSeesThePatch) {
  const World world = LoadWith(kThermalSideFile);
  const RayCaster caster(world.mesh);
  SimThermalCameraSettings settings;
  settings.noise_sigma_k = 0.0;
  settings.vignetting_corner_loss_k = 0.0;
  settings.mount_offset_m.setZero();
  settings.mount_error_rpy_deg.setZero();
  // The scanner at the room's centre looking along +x at the patched wall, 3 m away.
  const auto scanner_pose = [] {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(3.0, 2.0, 1.5);
    return pose;
  };
  SimThermalCamera camera(world, caster, scanner_pose, 1, settings);
  const drivers::ThermalImage image = camera.Shoot(0.0, 0.0);
  const double wall_k = 19.0 + kZeroCelsiusK;
  // The centre of the image is the patch's centre; 45° across 640 px at 3 m is 3.9 mm a pixel, so the 1 m × 0.3 m
  // patch spans about ±127 × ±38 px around it.
  const int cu = image.width / 2, cv = image.height / 2;
  EXPECT_NEAR(image.At(cu, cv), wall_k - 4.0, 0.01);
  EXPECT_NEAR(image.At(cu + 110, cv + 30), wall_k - 4.0, 0.01);
  EXPECT_NEAR(image.At(cu + 145, cv), wall_k, 0.01);
  EXPECT_NEAR(image.At(cu, cv - 50), wall_k, 0.01);
}

TEST_F(ThermalPatchesTest, ATriangleLabelsTemperatureWinsOverItsClassAndTheAmbient) {
  const World world = LoadWith(R"json({"temperatures_k": {"wall": 300.0},
                                       "thermal": {"ambient_c": 10.0, "by_class": {"wall": 19.0}}})json");
  const RayCaster caster(world.mesh);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {6.0, 2.0, 1.5}), 300.0, 1e-4);
  EXPECT_NEAR(TrueTemperatureK(world, caster, {2.0, 1.0, 0.0}), 10.0 + kZeroCelsiusK, 1e-4);
}

TEST_F(ThermalPatchesTest, BadThermalSectionsAreRefusedWithTheKeyAtFault) {
  const auto patch = [](const std::string& fields) {
    return R"json({"thermal": {"patches": [{"centre": [6, 2, 1.5], "normal": [-1, 0, 0], "size_m": [1, 0.3],
                   "delta_k": -4}, {)json" +
           fields + "}]}}";
  };
  const std::string full = R"json("centre": [6, 2, 1.5], "normal": [-1, 0, 0], "size_m": [1, 0.3], "delta_k": -4)json";
  EXPECT_EQ(ErrorLoadingWith(patch(full)), "");

  struct Case {
    std::string side_file;
    std::string message;
  };
  const std::vector<Case> cases = {
      {R"json({"thermal": {"ambient_c": "warm"}})json", "thermal.ambient_c: must be a number"},
      {R"json({"thermal": {"ambient_c": -300}})json", "thermal.ambient_c: -300.000000 °C is not a surface temperature"},
      {R"json({"thermal": {"by_class": {"roof": 12}}})json", "thermal.by_class: 'roof' is not a surface class"},
      {R"json({"thermal": {"by_class": {"wall": 3000}}})json", "thermal.by_class.wall:"},
      {R"json({"thermal": {"colour": 1}})json", "thermal: unknown key 'colour'"},
      {R"json({"thermal": []})json", "thermal: must be an object"},
      {R"json({"thermal": {"patches": {}}})json", "thermal.patches: must be an array"},
      {patch(R"json("centre": [6, 2], "normal": [-1, 0, 0], "size_m": [1, 0.3], "delta_k": -4)json"),
       "thermal.patches[1].centre: must be an array of 3 numbers"},
      {patch(R"json("centre": [6, 2, 1.5], "normal": [0, 0, 0], "size_m": [1, 0.3], "delta_k": -4)json"),
       "thermal.patches[1].normal: must not be zero"},
      {patch(R"json("centre": [6, 2, 1.5], "normal": [-1, 0, 0], "size_m": [1, 0], "delta_k": -4)json"),
       "thermal.patches[1].size_m: width and height must be positive"},
      {patch(R"json("centre": [6, 2, 1.5], "normal": [-1, 0, 0], "size_m": [1, "a"], "delta_k": -4)json"),
       "thermal.patches[1].size_m: element 1 is not a finite number"},
      {patch(R"json("centre": [6, 2, 1.5], "normal": [-1, 0, 0], "size_m": [1, 0.3], "delta_k": 500)json"),
       "thermal.patches[1].delta_k: must be a number of kelvin within ±200"},
      {patch(R"json("centre": [6, 2, 1.5], "normal": [-1, 0, 0], "size_m": [1, 0.3])json"),
       "thermal.patches[1]: a patch needs centre, normal, size_m and delta_k"},
      {patch(full + R"json(, "depth_m": 1)json"), "thermal.patches[1]: unknown key 'depth_m'"},
      // In mid-air, and on the wall but facing along it.
      {patch(R"json("centre": [3, 2, 1.5], "normal": [-1, 0, 0], "size_m": [1, 0.3], "delta_k": -4)json"),
       "thermal.patches[1]: its centre (3, 2, 1.5) lies on no surface of the model facing along its normal"},
      {patch(R"json("centre": [6, 2, 1.5], "normal": [0, 1, 0], "size_m": [1, 0.3], "delta_k": -4)json"),
       "thermal.patches[1]: its centre (6, 2, 1.5) lies on no surface of the model facing along its normal"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorLoadingWith(c.side_file);
    EXPECT_NE(error.find(c.message), std::string::npos) << "side file " << c.side_file << "\nerror: " << error;
    EXPECT_NE(error.find("room.obj.json"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace vantage::sim
