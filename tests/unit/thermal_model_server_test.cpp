// Runs the vantage-thermal-model binary on loopback and drives it through the generated stub: a scanned box room's
// six planes come back labelled, in the mission frame; a moved scan moves its planes; SyncPoses names the scans the
// service lacks (not an error); bad input is refused and changes nothing. The conversion to and from the wire alone
// too.

#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "model_conversion.hpp"
#include "support/service_process.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/thermal_model.grpc.pb.h"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage {
namespace {

// A 6 x 4 x 3 m room with its corner at the origin, as a scanner at `scanner` (mission frame) sees it: every face
// sampled on a 2 cm grid, 1 mm of range noise along the ray, the points in the scanner's frame.
constexpr double kLengthM = 6.0;
constexpr double kWidthM = 4.0;
constexpr double kHeightM = 3.0;

PointCloud BoxRoomScan(const Eigen::Isometry3d& scanner, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.001);
  const double step = 0.02;
  PointCloud mission;
  const auto add_face = [&](int fixed_axis, double fixed_value, double extent_a, double extent_b) {
    const int axis_a = (fixed_axis + 1) % 3;
    const int axis_b = (fixed_axis + 2) % 3;
    for (double a = step / 2; a < extent_a; a += step) {
      for (double b = step / 2; b < extent_b; b += step) {
        Eigen::Vector3d point;
        point[fixed_axis] = fixed_value;
        point[axis_a] = a;
        point[axis_b] = b;
        const Eigen::Vector3d ray = (point - scanner.translation()).normalized();
        mission.points.push_back(point + noise(random) * ray);
      }
    }
  };
  const double extents[3] = {kLengthM, kWidthM, kHeightM};
  for (int axis = 0; axis < 3; ++axis) {
    const double extent_a = extents[(axis + 1) % 3];
    const double extent_b = extents[(axis + 2) % 3];
    add_face(axis, 0.0, extent_a, extent_b);
    add_face(axis, extents[axis], extent_a, extent_b);
  }
  return Transformed(mission, scanner.inverse());
}

struct Face {
  const char* name;
  v1::PlaneLabel label;
  Eigen::Vector3d normal;  // into the room
  double offset_m;
  double area_m2;
};

std::vector<Face> BoxFaces() {
  return {
      {"floor", v1::PLANE_LABEL_FLOOR, Eigen::Vector3d::UnitZ(), 0.0, kLengthM * kWidthM},
      {"ceiling", v1::PLANE_LABEL_CEILING, -Eigen::Vector3d::UnitZ(), -kHeightM, kLengthM * kWidthM},
      {"west wall", v1::PLANE_LABEL_WALL, Eigen::Vector3d::UnitX(), 0.0, kWidthM * kHeightM},
      {"east wall", v1::PLANE_LABEL_WALL, -Eigen::Vector3d::UnitX(), -kLengthM, kWidthM * kHeightM},
      {"south wall", v1::PLANE_LABEL_WALL, Eigen::Vector3d::UnitY(), 0.0, kLengthM * kHeightM},
      {"north wall", v1::PLANE_LABEL_WALL, -Eigen::Vector3d::UnitY(), -kWidthM, kLengthM * kHeightM},
  };
}

Eigen::Vector3d Vec(const v1::Vector3& vector) { return {vector.x(), vector.y(), vector.z()}; }

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

// The plane of `model` whose normal is nearest `face`'s, or null.
const v1::Plane* Matching(const v1::PlaneModel& model, const Face& face) {
  const v1::Plane* best = nullptr;
  for (const v1::Plane& plane : model.planes()) {
    if (AngleDeg(Vec(plane.normal()), face.normal) > 5.0) continue;
    if (best == nullptr || plane.area_m2() > best->area_m2()) best = &plane;
  }
  return best;
}

class ThermalModelServer : public ::testing::Test {
 protected:
  void SetUp() override {
    service_ = std::make_unique<testing::ServiceProcess>(VANTAGE_THERMAL_MODEL_BINARY);
    stub_ = v1::ThermalModel::NewStub(MakeChannel(service_->channel_settings()));
  }

  static v1::AddScanRequest ScanRequest(const std::string& scan_id, const Eigen::Isometry3d& pose,
                                        const PointCloud& scanner_points) {
    v1::AddScanRequest request;
    request.set_mission_id("m1");
    request.set_scan_id(scan_id);
    *request.mutable_pose() = ToProto(pose, "mission");
    for (const v1::PackedCloud& chunk : PackChunks(scanner_points)) *request.add_chunks() = chunk;
    return request;
  }

  static std::unique_ptr<grpc::ClientContext> Context() {
    auto context = std::make_unique<grpc::ClientContext>();
    context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    return context;
  }
  grpc::Status Add(const v1::AddScanRequest& request, v1::AddScanResponse* response = nullptr) {
    v1::AddScanResponse ignored;
    return stub_->AddScan(Context().get(), request, response ? response : &ignored);
  }
  grpc::Status Sync(const v1::SyncPosesRequest& request, v1::SyncPosesResponse& response) {
    return stub_->SyncPoses(Context().get(), request, &response);
  }
  v1::PlaneModel Planes(const std::string& mission_id = "m1") {
    v1::GetPlanesRequest request;
    request.set_mission_id(mission_id);
    v1::PlaneModel model;
    const grpc::Status status = stub_->GetPlanes(Context().get(), request, &model);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return model;
  }

  const Eigen::Isometry3d scanner_ = PlanarPose(2.5, 1.8, 0.4, 1.4);
  std::unique_ptr<testing::ServiceProcess> service_;
  std::unique_ptr<v1::ThermalModel::Stub> stub_;
};

TEST_F(ThermalModelServer, ABoxRoomsSixPlanesComeBackLabelledInTheMissionFrame) {
  v1::AddScanResponse added;
  const grpc::Status status = Add(ScanRequest("s1", scanner_, BoxRoomScan(scanner_, 1)), &added);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(added.scans_in_map(), 1u);
  EXPECT_EQ(added.stats().planes(), 6u);

  const v1::PlaneModel model = Planes();
  EXPECT_EQ(model.mission_id(), "m1");
  EXPECT_EQ(model.frame(), "mission");
  ASSERT_EQ(model.scan_ids_size(), 1);
  EXPECT_EQ(model.scan_ids(0), "s1");
  EXPECT_FALSE(model.updated_at().empty());
  ASSERT_EQ(model.planes_size(), 6);
  for (const Face& face : BoxFaces()) {
    const v1::Plane* plane = Matching(model, face);
    ASSERT_NE(plane, nullptr) << face.name;
    EXPECT_EQ(plane->label(), face.label) << face.name;
    EXPECT_LT(AngleDeg(Vec(plane->normal()), face.normal), 1.0) << face.name;
    EXPECT_NEAR(plane->offset_m(), face.offset_m, 0.01) << face.name;
    EXPECT_NEAR(plane->area_m2(), face.area_m2, 0.1 * face.area_m2) << face.name;
    EXPECT_GE(plane->vertices_size(), 3) << face.name;
    EXPECT_GE(plane->triangles_size(), 3) << face.name;
    EXPECT_EQ(plane->triangles_size() % 3, 0) << face.name;
    EXPECT_GT(plane->points(), 100u) << face.name;
    EXPECT_LT(plane->rmse_m(), 0.005) << face.name;
    // Every vertex lies on the plane, in the mission frame (not the scanner's).
    for (const v1::Vector3& vertex : plane->vertices()) {
      EXPECT_NEAR(Vec(plane->normal()).dot(Vec(vertex)), plane->offset_m(), 0.02) << face.name;
    }
  }
}

TEST_F(ThermalModelServer, SyncPosesMovesScansAndNamesTheOnesItLacks) {
  ASSERT_TRUE(Add(ScanRequest("s1", scanner_, BoxRoomScan(scanner_, 1))).ok());
  // The pose graph moved s1 by 10 cm along x; s2 and s3 were never sent (a restarted service, say).
  const Eigen::Isometry3d moved = Eigen::Translation3d(0.1, 0.0, 0.0) * scanner_;
  v1::SyncPosesRequest request;
  request.set_mission_id("m1");
  for (const auto& [id, pose] :
       std::vector<std::pair<std::string, Eigen::Isometry3d>>{{"s1", moved}, {"s2", scanner_}, {"s3", scanner_}}) {
    v1::ScanPose* scan = request.add_scans();
    scan->set_scan_id(id);
    *scan->mutable_pose() = ToProto(pose, "mission");
  }
  v1::SyncPosesResponse response;
  const grpc::Status status = Sync(request, response);
  ASSERT_TRUE(status.ok()) << "missing scans are an answer, not an error: " << status.error_message();
  ASSERT_EQ(response.missing_scan_ids_size(), 2);
  EXPECT_EQ(response.missing_scan_ids(0), "s2");
  EXPECT_EQ(response.missing_scan_ids(1), "s3");
  EXPECT_EQ(response.scans_in_map(), 1u);

  // The points moved with the scan: the west wall is now at x = 0.1, the east one at x = 6.1.
  const v1::PlaneModel model = Planes();
  const v1::Plane* west = Matching(model, BoxFaces()[2]);
  const v1::Plane* east = Matching(model, BoxFaces()[3]);
  ASSERT_NE(west, nullptr);
  ASSERT_NE(east, nullptr);
  EXPECT_NEAR(west->offset_m(), 0.1, 0.01);
  EXPECT_NEAR(east->offset_m(), -6.1, 0.01);

  // A mission the service never saw: an empty model, every scan missing.
  EXPECT_EQ(Planes("m-unknown").planes_size(), 0);
  request.set_mission_id("m2");
  ASSERT_TRUE(Sync(request, response).ok());
  EXPECT_EQ(response.missing_scan_ids_size(), 3);
}

TEST_F(ThermalModelServer, RefusesBadInputAndChangesNothing) {
  const PointCloud points = BoxRoomScan(scanner_, 2);
  ASSERT_TRUE(Add(ScanRequest("s1", scanner_, points)).ok());
  const v1::PlaneModel before = Planes();

  v1::AddScanRequest no_mission = ScanRequest("s2", scanner_, points);
  no_mission.clear_mission_id();
  EXPECT_EQ(Add(no_mission).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  v1::AddScanRequest no_chunks = ScanRequest("s2", scanner_, points);
  no_chunks.clear_chunks();
  EXPECT_EQ(Add(no_chunks).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  v1::AddScanRequest not_finite = ScanRequest("s2", scanner_, points);
  not_finite.mutable_pose()->set_x(std::nan(""));
  EXPECT_EQ(Add(not_finite).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  v1::AddScanRequest not_unit = ScanRequest("s2", scanner_, points);
  not_unit.mutable_pose()->set_qw(3.0);
  EXPECT_EQ(Add(not_unit).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  v1::AddScanRequest corrupt = ScanRequest("s2", scanner_, points);
  corrupt.mutable_chunks(0)->set_crc32(corrupt.chunks(0).crc32() ^ 1u);
  const grpc::Status corrupt_status = Add(corrupt);
  EXPECT_EQ(corrupt_status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  v1::AddScanRequest truncated = ScanRequest("s2", scanner_, points);
  truncated.mutable_chunks(0)->set_point_count(truncated.chunks(0).point_count() + 1000);
  EXPECT_EQ(Add(truncated).error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  v1::SyncPosesRequest twice;
  twice.set_mission_id("m1");
  for (int i = 0; i < 2; ++i) {
    v1::ScanPose* scan = twice.add_scans();
    scan->set_scan_id("s1");
    *scan->mutable_pose() = ToProto(Eigen::Translation3d(0.5, 0, 0) * scanner_, "mission");
  }
  v1::SyncPosesResponse response;
  EXPECT_EQ(Sync(twice, response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  v1::SyncPosesRequest infinite;
  infinite.set_mission_id("m1");
  v1::ScanPose* scan = infinite.add_scans();
  scan->set_scan_id("s1");
  *scan->mutable_pose() = ToProto(scanner_, "mission");
  scan->mutable_pose()->set_z(INFINITY);
  EXPECT_EQ(Sync(infinite, response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  const v1::PlaneModel after = Planes();
  ASSERT_EQ(after.scan_ids_size(), 1);
  ASSERT_EQ(after.planes_size(), before.planes_size());
  for (int i = 0; i < after.planes_size(); ++i) {
    EXPECT_DOUBLE_EQ(after.planes(i).offset_m(), before.planes(i).offset_m());
  }
}

TEST(ThermalModelConversion, APlaneSurvivesTheWireUnchanged) {
  thermal_model::Plane plane;
  plane.id = 7;
  plane.label = thermal_model::PlaneLabel::kCeiling;
  plane.confidence = 0.8;
  plane.normal = -Eigen::Vector3d::UnitZ();
  plane.offset_m = -3.0;
  plane.centroid = {1.0, 2.0, 3.0};
  plane.vertices = {{0, 0, 3}, {0, 4, 3}, {2, 4, 3}, {2, 0, 3}};
  plane.holes = {{{0.5, 1, 3}, {1, 1, 3}, {1, 2, 3}}};
  plane.triangles = {0, 1, 2, 0, 2, 3};
  plane.area_m2 = 7.75;
  plane.points = 12345;
  plane.rmse_m = 0.0015;
  const thermal_model::Plane back = thermal_model::FromProto(thermal_model::ToProto(plane));
  EXPECT_EQ(back.id, plane.id);
  EXPECT_EQ(back.label, plane.label);
  EXPECT_EQ(back.confidence, plane.confidence);
  EXPECT_EQ(back.normal, plane.normal);
  EXPECT_EQ(back.offset_m, plane.offset_m);
  EXPECT_EQ(back.centroid, plane.centroid);
  EXPECT_EQ(back.vertices, plane.vertices);
  EXPECT_EQ(back.holes, plane.holes);
  EXPECT_EQ(back.triangles, plane.triangles);
  EXPECT_EQ(back.area_m2, plane.area_m2);
  EXPECT_EQ(back.points, plane.points);
  EXPECT_EQ(back.rmse_m, plane.rmse_m);
  EXPECT_EQ(thermal_model::ToProto(thermal_model::PlaneLabel::kOther), v1::PLANE_LABEL_OTHER);
  EXPECT_EQ(thermal_model::FromProto(v1::PLANE_LABEL_UNSPECIFIED), thermal_model::PlaneLabel::kOther);
  EXPECT_THROW(thermal_model::CheckedPose(v1::Pose(), "an unset pose"), std::invalid_argument);
}

}  // namespace
}  // namespace vantage
