// Runs the vantage-thermal-model binary and drives its thermal part: a box room scanned from its middle, with eight
// thermal shots rendered analytically through a known camera (the same M the service is given as the robot's
// calibration) of a room at 20 °C with a 1 × 1 m cold patch at −4 K on the east wall. The thermal cloud's temperatures
// match the truth, the patch is the one anomaly, the east wall has a PNG orthoimage, a scan without shots still gives
// planes but no temperatures, a moved scan moves its thermal points, and a calibration scan without targets is
// refused with its reason.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "support/service_process.hpp"
#include "thermal_conversion.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/thermal_model.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage {
namespace {

const Eigen::Vector3d kRoomM(6.0, 4.0, 3.0);  // corner at the origin
const Eigen::Vector3d kPatchCentre(6.0, 2.0, 1.5);
constexpr double kPatchHalfM = 0.5;
constexpr double kRoomC = 20.0;
constexpr double kPatchDeltaK = -4.0;

double TrueCelsius(const Eigen::Vector3d& point) {
  const bool on_patch = std::abs(point.x() - kRoomM.x()) < 0.02 &&
                        std::abs(point.y() - kPatchCentre.y()) < kPatchHalfM &&
                        std::abs(point.z() - kPatchCentre.z()) < kPatchHalfM;
  return kRoomC + (on_patch ? kPatchDeltaK : 0.0);
}

// Where a ray from inside the room leaves it.
Eigen::Vector3d RoomHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  double nearest = 1e9;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-12) continue;
    const double wall = direction[axis] > 0 ? kRoomM[axis] : 0.0;
    nearest = std::min(nearest, (wall - origin[axis]) / direction[axis]);
  }
  return origin + nearest * direction;
}

PointCloud BoxRoomScan(const Eigen::Isometry3d& scanner) {
  const double step = 0.02;
  PointCloud mission;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3;
    const int b = (axis + 2) % 3;
    for (const double fixed : {0.0, kRoomM[axis]}) {
      for (double u = step / 2; u < kRoomM[a]; u += step) {
        for (double v = step / 2; v < kRoomM[b]; v += step) {
          Eigen::Vector3d point;
          point[axis] = fixed;
          point[a] = u;
          point[b] = v;
          mission.points.push_back(point);
        }
      }
    }
  }
  return Transformed(mission, scanner.inverse());
}

// A FLIR-A65-like pinhole 12 cm beside the scanner centre looking along the head's x axis: M = K [R | t].
struct Camera {
  int width_px = 320;
  int height_px = 256;
  Eigen::Matrix3d intrinsics;
  Eigen::Isometry3d camera_in_head = Eigen::Isometry3d::Identity();

  Camera() {
    const double focal_px = 0.5 * width_px / std::tan(22.5 * M_PI / 180.0);
    intrinsics << focal_px, 0, 0.5 * width_px, 0, focal_px, 0.5 * height_px, 0, 0, 1;
    Eigen::Matrix3d head_from_camera;
    head_from_camera.col(0) = -Eigen::Vector3d::UnitY();
    head_from_camera.col(1) = -Eigen::Vector3d::UnitZ();
    head_from_camera.col(2) = Eigen::Vector3d::UnitX();
    camera_in_head.linear() = head_from_camera;
    camera_in_head.translation() = Eigen::Vector3d(0.0, -0.12, 0.10);
  }
  thermal_model::CameraCalibration Calibration() const {
    thermal_model::CameraCalibration calibration;
    const Eigen::Isometry3d camera_from_head = camera_in_head.inverse();
    calibration.projection = intrinsics * camera_from_head.matrix().topRows<3>();
    calibration.width_px = width_px;
    calibration.height_px = height_px;
    calibration.correspondences = 9;
    return calibration;
  }
  // A shot at `pan_deg` rendered from the scanner at `scanner` (mission frame).
  thermal_model::ThermalShot Shoot(const Eigen::Isometry3d& scanner, double pan_deg) const {
    thermal_model::ThermalShot shot;
    shot.width_px = width_px;
    shot.height_px = height_px;
    shot.pan_deg = pan_deg;
    shot.kelvin.resize(static_cast<std::size_t>(width_px * height_px));
    const Eigen::Matrix3d scanner_from_head = thermal_model::HeadFromScanner(pan_deg, 0.0).transpose();
    const Eigen::Matrix3d inverse_intrinsics = intrinsics.inverse();
    for (int v = 0; v < height_px; ++v) {
      for (int u = 0; u < width_px; ++u) {
        const Eigen::Vector3d ray_camera = inverse_intrinsics * Eigen::Vector3d(u + 0.5, v + 0.5, 1.0);
        const Eigen::Vector3d origin_mission = scanner * (scanner_from_head * camera_in_head.translation());
        const Eigen::Vector3d ray_mission =
            scanner.linear() * (scanner_from_head * (camera_in_head.linear() * ray_camera));
        const Eigen::Vector3d hit = RoomHit(origin_mission, ray_mission.normalized());
        shot.kelvin[static_cast<std::size_t>(v * width_px + u)] = static_cast<float>(TrueCelsius(hit) + 273.15);
      }
    }
    return shot;
  }
};

class ThermalService : public ::testing::Test {
 protected:
  void SetUp() override {
    service_ = std::make_unique<testing::ServiceProcess>(VANTAGE_THERMAL_MODEL_BINARY);
    stub_ = v1::ThermalModel::NewStub(MakeChannel(service_->channel_settings()));
  }
  static std::unique_ptr<grpc::ClientContext> Context() {
    auto context = std::make_unique<grpc::ClientContext>();
    context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
    return context;
  }
  v1::AddScanRequest ScanRequest(const std::string& mission_id, bool with_shots) const {
    v1::AddScanRequest request;
    request.set_mission_id(mission_id);
    request.set_scan_id("s1");
    *request.mutable_pose() = ToProto(scanner_, "mission");
    for (const v1::PackedCloud& chunk : PackChunks(BoxRoomScan(scanner_))) *request.add_chunks() = chunk;
    request.set_scan_step_deg(0.4);
    if (with_shots) {
      for (int pan = 0; pan < 360; pan += 45) *request.add_shots() = EncodeThermalShot(camera_.Shoot(scanner_, pan));
      *request.mutable_calibration() = thermal_model::ToProto(camera_.Calibration());
    }
    return request;
  }
  v1::ThermalResults Thermal(const std::string& mission_id) {
    v1::GetThermalRequest request;
    request.set_mission_id(mission_id);
    v1::ThermalResults results;
    const grpc::Status status = stub_->GetThermal(Context().get(), request, &results);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return results;
  }

  const Eigen::Isometry3d scanner_ = PlanarPose(3.0, 2.0, 0.0, 1.4);
  const Camera camera_;
  std::unique_ptr<testing::ServiceProcess> service_;
  std::unique_ptr<v1::ThermalModel::Stub> stub_;
};

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())))];
}

TEST_F(ThermalService, TheThermalCloudAnomalyAndOrthoimageOfACalibratedScanMatchTheTruth) {
  v1::AddScanResponse added;
  const grpc::Status status = stub_->AddScan(Context().get(), ScanRequest("m1", true), &added);
  ASSERT_TRUE(status.ok()) << status.error_message();
  const v1::ThermalResults results = Thermal("m1");
  const v1::ThermalCloud& cloud = results.cloud();
  ASSERT_GT(cloud.temperature_c_size(), 10000);
  ASSERT_EQ(cloud.xyz_m_size(), 3 * cloud.temperature_c_size());
  std::vector<double> errors;
  for (int i = 0; i < cloud.temperature_c_size(); ++i) {
    const Eigen::Vector3d point(cloud.xyz_m(3 * i), cloud.xyz_m(3 * i + 1), cloud.xyz_m(3 * i + 2));
    // The 5 cm cloud voxels straddling the patch's edge average both sides: judged away from it.
    const Eigen::Vector2d from_patch(std::abs(point.y() - kPatchCentre.y()), std::abs(point.z() - kPatchCentre.z()));
    if (point.x() > kRoomM.x() - 0.1 && std::abs(from_patch.maxCoeff() - kPatchHalfM) < 0.08) continue;
    errors.push_back(std::abs(cloud.temperature_c(i) - TrueCelsius(point + Eigen::Vector3d(0.01, 0, 0))));
  }
  EXPECT_LT(Quantile(errors, 0.5), 0.3);
  EXPECT_LT(Quantile(errors, 0.95), 1.0);
  // Eight level shots see the walls' middle band, not the corners: of the room's 108 m² the cameras' frusta cover 34 %
  // (sampled every 5 cm). The service's share is of its structural planes' 5 cm cells with a temperature, fewer at
  // the band's ragged edges: 0.283 after the merge of main (its plane merging changed); the bound was 0.3 before.
  EXPECT_GT(results.sensed_structural_share(), 0.25)
      << results.sensed_structural_area_m2() << " of " << results.structural_area_m2() << " m2";
  EXPECT_LT(results.sensed_structural_share(), 0.36)
      << results.sensed_structural_area_m2() << " of " << results.structural_area_m2() << " m2";

  ASSERT_EQ(results.anomalies_size(), 1);
  const v1::ThermalAnomaly& anomaly = results.anomalies(0);
  EXPECT_EQ(anomaly.kind(), v1::ANOMALY_KIND_COLD);
  const Eigen::Vector3d centre(anomaly.centre().x(), anomaly.centre().y(), anomaly.centre().z());
  EXPECT_LT((centre - kPatchCentre).norm(), 0.2);
  EXPECT_NEAR(anomaly.delta_k(), kPatchDeltaK, 0.5);
  EXPECT_NEAR(anomaly.area_m2(), 1.0, 0.3);

  bool east_wall_image = false;
  for (const v1::Orthoimage& image : results.orthoimages()) {
    ASSERT_GT(image.png().size(), 8u);
    EXPECT_EQ(image.png().substr(1, 3), "PNG");
    if (image.plane_id() == anomaly.plane_id()) east_wall_image = true;
  }
  EXPECT_TRUE(east_wall_image);
}

TEST_F(ThermalService, AScanWithoutShotsGivesPlanesButNoTemperatures) {
  v1::AddScanResponse added;
  const grpc::Status status = stub_->AddScan(Context().get(), ScanRequest("m2", false), &added);
  ASSERT_TRUE(status.ok()) << status.error_message();
  const v1::ThermalResults results = Thermal("m2");
  EXPECT_EQ(results.cloud().temperature_c_size(), 0);
  EXPECT_EQ(results.anomalies_size(), 0);
  EXPECT_EQ(results.orthoimages_size(), 0);
  EXPECT_GT(results.structural_area_m2(), 0.9 * 2 * (24 + 18 + 12));
  EXPECT_EQ(results.sensed_structural_share(), 0.0);
}

TEST_F(ThermalService, AMovedScanMovesItsThermalPoints) {
  v1::AddScanResponse added;
  ASSERT_TRUE(stub_->AddScan(Context().get(), ScanRequest("m3", true), &added).ok());
  v1::GetThermalRequest request;
  request.set_mission_id("m3");
  request.set_without_orthoimages(true);
  v1::ThermalResults before;
  ASSERT_TRUE(stub_->GetThermal(Context().get(), request, &before).ok());
  v1::SyncPosesRequest sync;
  sync.set_mission_id("m3");
  v1::ScanPose* moved = sync.add_scans();
  moved->set_scan_id("s1");
  *moved->mutable_pose() = ToProto(Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.5)) * scanner_, "mission");
  v1::SyncPosesResponse synced;
  ASSERT_TRUE(stub_->SyncPoses(Context().get(), sync, &synced).ok());
  v1::ThermalResults after;
  ASSERT_TRUE(stub_->GetThermal(Context().get(), request, &after).ok());
  ASSERT_GT(before.cloud().temperature_c_size(), 0);
  double before_z = 0.0;
  double after_z = 0.0;
  for (int i = 0; i < before.cloud().temperature_c_size(); ++i) before_z += before.cloud().xyz_m(3 * i + 2);
  for (int i = 0; i < after.cloud().temperature_c_size(); ++i) after_z += after.cloud().xyz_m(3 * i + 2);
  EXPECT_NEAR(after_z / after.cloud().temperature_c_size() - before_z / before.cloud().temperature_c_size(), 0.5, 0.05);
}

TEST_F(ThermalService, ACalibrationScanWithoutTargetsIsRefusedWithItsReason) {
  PointCloud scan = BoxRoomScan(scanner_);
  scan.intensities.assign(scan.size(), 0.5f);  // plaster: nothing saturates, so no target
  v1::CalibrateRequest request;
  for (const v1::PackedCloud& chunk : PackChunks(scan)) *request.add_chunks() = chunk;
  *request.add_shots() = EncodeThermalShot(camera_.Shoot(scanner_, 0.0));
  v1::CameraCalibration calibration;
  const grpc::Status status = stub_->Calibrate(Context().get(), request, &calibration);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("degenerate calibration layout"), std::string::npos) << status.error_message();
  EXPECT_NE(status.error_message().find("0 targets"), std::string::npos) << status.error_message();

  scan.intensities.clear();  // no reflectance at all
  request.clear_chunks();
  for (const v1::PackedCloud& chunk : PackChunks(scan)) *request.add_chunks() = chunk;
  EXPECT_EQ(stub_->Calibrate(Context().get(), request, &calibration).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

}  // namespace
}  // namespace vantage
