// The orchestrator driving the REAL registration, planner and thermal-model services (their binaries, on loopback) over
// a real
// PostgreSQL, with scans ray-cast in the simulated two-room world and an odometry that drifts. The robot's side is
// played by the test: it follows the stored plans in the world frame and uploads through the store.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "mission/grpc/orchestrator.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/world.hpp"
#include "support/database/store_fixture.hpp"
#include "support/service_process.hpp"
#include "vantage/auth/token.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/v1/enum_words.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage::mission {
namespace {

class MissionOrchestratorTest : public testing::StoreFixture {
 protected:
  void SetUp() override {
    StoreFixture::SetUp();
    registration_ = std::make_unique<vantage::testing::ServiceProcess>(VANTAGE_REGISTRATION_BINARY);
    planner_ = std::make_unique<vantage::testing::ServiceProcess>(VANTAGE_NBV_BINARY);
    thermal_model_ = std::make_unique<vantage::testing::ServiceProcess>(VANTAGE_THERMAL_MODEL_BINARY);
    const v1::Robot robot = store_->RegisterRobot("sim-1");
    v1::MissionSettings settings;
    settings.set_horizontal_step_deg(0.5);
    settings.set_vertical_step_deg(0.5);
    mission_ = store_->CreateMission(robot.robot_id(), "two rooms", WithDefaults(settings));
  }

  std::unique_ptr<Orchestrator> NewOrchestrator(int max_attempts = 20) {
    OrchestratorSettings settings;
    settings.retry.max_attempts = max_attempts;
    settings.retry.initial_backoff = std::chrono::milliseconds(100);
    settings.map_snapshot_every_scans = 1;
    return std::make_unique<Orchestrator>(
        *store_, notifier_, v1::Registration::NewStub(MakeChannel(registration_->channel_settings())),
        v1::Planner::NewStub(MakeChannel(planner_->channel_settings())),
        v1::ThermalModel::NewStub(MakeChannel(thermal_model_->channel_settings())), settings);
  }

  // Scans at a true world pose and stores the scan as the robot would upload it, with the drifted odometry pose.
  // `imu_motion`: the motion since the previous scan as the robot's IMU measured it.
  v1::ScanHeader ScanAndStore(std::uint32_t sequence, const Eigen::Isometry3d& true_scanner_world,
                              const Eigen::Isometry3d& odom_from_world,
                              std::optional<Eigen::Isometry3d> imu_motion = std::nullopt) {
    drivers::ScanSettings scan_settings;
    scan_settings.horizontal_step_deg = 0.5;
    scan_settings.vertical_step_deg = 0.5;
    const drivers::Scan scan = scanner_.CaptureAt(true_scanner_world, scan_settings);
    const std::vector<v1::PackedCloud> chunks = PackChunks(scan.points);
    v1::ScanHeader header;
    header.set_scan_id(mission_.mission_id().substr(0, 8) + "-scan-" + std::to_string(sequence));
    header.set_robot_id(mission_.robot_id());
    header.set_mission_id(mission_.mission_id());
    header.set_sequence(sequence);
    *header.mutable_odometry_pose() = ToProto(odom_from_world * true_scanner_world, "odom");
    *header.mutable_true_pose() = ToProto(true_scanner_world, "world");
    header.mutable_scanner()->set_scanner_height_m(1.4);
    header.mutable_scanner()->set_max_range_m(70.0);
    header.set_chunk_count(static_cast<std::uint32_t>(chunks.size()));
    header.set_point_count(scan.points.size());
    if (imu_motion) {
      *header.mutable_imu_motion() = ToProto(*imu_motion, "previous_scan");
      header.set_imu_motion_from_scan_id(mission_.mission_id().substr(0, 8) + "-scan-" + std::to_string(sequence - 1));
    }
    std::map<std::uint32_t, v1::PackedCloud> by_index;
    for (std::size_t i = 0; i < chunks.size(); ++i) by_index[static_cast<std::uint32_t>(i)] = chunks[i];
    EXPECT_TRUE(store_->StoreScan(header, by_index).complete);
    return header;
  }

  static bool HasFloorFacingUp(const v1::PlaneModel& model) {
    for (const v1::Plane& plane : model.planes()) {
      if (plane.label() == v1::PLANE_LABEL_FLOOR && plane.normal().z() > 0.999) return true;
    }
    return false;
  }

  void RunUntilIdle(Orchestrator& orchestrator) {
    for (int pass = 0; pass < 20 && orchestrator.RunOnce(); ++pass) {
    }
  }

  ChangeNotifier notifier_;
  std::unique_ptr<vantage::testing::ServiceProcess> registration_;
  std::unique_ptr<vantage::testing::ServiceProcess> planner_;
  std::unique_ptr<vantage::testing::ServiceProcess> thermal_model_;
  v1::Mission mission_;
  sim::World world_ = sim::MakeTwoRooms(1);
  sim::RayCaster caster_{world_.mesh};
  sim::SimScanner scanner_{caster_, [] { return Eigen::Isometry3d::Identity(); }, 7};
};

TEST_F(MissionOrchestratorTest, ScansAreRegisteredAndPlannedAndServiceRestartsAreResynced) {
  // The odometry frame is off the world by 0.3 m and 4° before the first scan (it starts wherever the base booted).
  const Eigen::Isometry3d odom_from_world = PlanarPose(0.3, -0.2, 4.0 * M_PI / 180.0);
  const Eigen::Isometry3d first_world =
      PlanarPose(world_.default_start.x, world_.default_start.y, world_.default_start.yaw_rad, 1.4);
  ScanAndStore(1, first_world, odom_from_world);
  {
    std::unique_ptr<Orchestrator> orchestrator = NewOrchestrator();
    RunUntilIdle(*orchestrator);
  }
  std::vector<v1::ScanRecord> scans = store_->ListScans(mission_.mission_id());
  ASSERT_EQ(scans.size(), 1u);
  ASSERT_TRUE(scans[0].registered()) << scans[0].quality().reason();
  const std::optional<StoredPlan> plan = store_->FindPlan(mission_.mission_id(), 1, v1::PHASE_STRUCTURAL);
  ASSERT_TRUE(plan.has_value());
  ASSERT_FALSE(plan->plan.stop()) << plan->plan.stop_reason();
  EXPECT_EQ(store_->GetMission(mission_.mission_id())->state(), v1::MISSION_STATE_MOVING);
  // The plan step stored the thermal model's planes of scan 1, in the mission frame (levelled: the floor faces +Z).
  std::optional<v1::PlaneModel> planes = store_->LatestPlaneModel(mission_.mission_id());
  ASSERT_TRUE(planes.has_value());
  ASSERT_EQ(planes->scan_ids_size(), 1);
  EXPECT_EQ(planes->scan_ids(0), scans[0].header().scan_id());
  EXPECT_TRUE(HasFloorFacingUp(*planes));

  // The mission frame is the first scan's normalized frame: world ← mission from the first scan's truth.
  const Eigen::Isometry3d world_from_mission = first_world * ToIsometry(scans[0].estimated_pose()).inverse();
  const Eigen::Isometry3d first_world_in_mission = ToIsometry(scans[0].estimated_pose());
  const v1::Pose2D& next = plan->plan.next_pose();
  const Eigen::Isometry3d next_mission = PlanarPose(next.x(), next.y(), next.yaw_rad(), 1.4);
  // The robot arrives with the drift of one more leg (15 cm, 2°) which only registration can see.
  const Eigen::Isometry3d second_world = world_from_mission * next_mission;
  const Eigen::Isometry3d leg_drift = PlanarPose(0.15, 0.05, 2.0 * M_PI / 180.0);
  EXPECT_TRUE(sim::IsFreeInterior(world_, second_world.translation().x(), second_world.translation().y()))
      << "the planner's next view is inside the building";

  // The three services crash and come back with empty caches; the new orchestrator (as after its own restart) must
  // re-send scan 1 to each before scan 2 can be registered, modelled and planned.
  registration_->Kill();
  planner_->Kill();
  thermal_model_->Kill();
  registration_->Start();
  planner_->Start();
  thermal_model_->Start();
  store_->TransitionMission(mission_.mission_id(), v1::MISSION_STATE_SCANNING, "robot scans");
  ScanAndStore(2, second_world, leg_drift * odom_from_world);
  {
    std::unique_ptr<Orchestrator> orchestrator = NewOrchestrator();
    RunUntilIdle(*orchestrator);
  }
  scans = store_->ListScans(mission_.mission_id());
  ASSERT_EQ(scans.size(), 2u);
  const v1::Mission after = *store_->GetMission(mission_.mission_id());
  const Eigen::Isometry3d truth_mission = world_from_mission.inverse() * second_world;
  const Eigen::Isometry3d estimated = ToIsometry(scans[1].estimated_pose());
  std::printf("scan 2: passed=%d error %.4f m %.3f deg (odometry prior was off by ~0.16 m, 2 deg); %s\n",
              scans[1].quality().passed(), TranslationDistance(estimated, truth_mission),
              RotationAngleDeg(estimated, truth_mission), scans[1].quality().reason().c_str());
  if (scans[1].quality().passed()) {
    EXPECT_LT(TranslationDistance(estimated, truth_mission), 0.02);
    EXPECT_LT(RotationAngleDeg(estimated, truth_mission), 0.2);
    ASSERT_TRUE(store_->FindPlan(mission_.mission_id(), 2, v1::PHASE_STRUCTURAL).has_value())
        << "the planner was resynced with scan 1 and planned after scan 2";
    // The pose graph refined both scans (the reference stays where normalization put it); the listed poses above
    // are the refined ones.
    bool refined = false;
    for (const v1::MissionEvent& event : store_->ListEvents(mission_.mission_id(), 0, 1000)) {
      refined = refined || (event.type() == "poses.refined" && event.json().find("\"scans\": 2") != std::string::npos);
    }
    EXPECT_TRUE(refined) << "a poses.refined event for both scans";
    // The restarted planner was given the map snapshot stored after scan 1, not scan 1 again.
    const std::optional<v1::MapSnapshot> snapshot = store_->LatestMapSnapshot(mission_.mission_id());
    ASSERT_TRUE(snapshot.has_value());
    EXPECT_EQ(snapshot->scan_ids_size(), 2) << "the snapshot after scan 2 holds both scans";
    EXPECT_GT(snapshot->data().size(), 1000u);
    bool resumed = false;
    for (const v1::MissionEvent& event : store_->ListEvents(mission_.mission_id(), 0, 1000)) {
      resumed = resumed || (event.type() == "planner.resumed" &&
                            event.json().find("\"from_snapshot_scans\": 1") != std::string::npos);
    }
    EXPECT_TRUE(resumed) << "a planner.resumed event from the one-scan snapshot";
    // The restarted thermal-model service was re-sent scan 1 before scan 2: the stored planes are built from both.
    planes = store_->LatestPlaneModel(mission_.mission_id());
    ASSERT_TRUE(planes.has_value());
    ASSERT_EQ(planes->scan_ids_size(), 2);
    EXPECT_EQ(planes->scan_ids(0), scans[0].header().scan_id());
    EXPECT_EQ(planes->scan_ids(1), scans[1].header().scan_id());
    EXPECT_TRUE(HasFloorFacingUp(*planes));
    EXPECT_LT(TranslationDistance(ToIsometry(scans[0].estimated_pose()), first_world_in_mission), 1e-6);
    EXPECT_TRUE(after.state() == v1::MISSION_STATE_MOVING || after.state() == v1::MISSION_STATE_COMPLETED);
  } else {
    // A failed gate is never merged: the robot is sent to rescan from a nudged pose.
    const std::optional<StoredPlan> rescan = store_->FindPlan(mission_.mission_id(), 2, v1::PHASE_STRUCTURAL);
    ASSERT_TRUE(rescan.has_value());
    EXPECT_EQ(rescan->kind, "rescan");
    EXPECT_EQ(rescan->plan.path_size(), 1);
    EXPECT_EQ(after.state(), v1::MISSION_STATE_MOVING);
    EXPECT_EQ(after.scans_registered(), 1u);
  }
}

// The plan step starts by bringing the thermal model up to date, so while the thermal-model service is down the step
// is postponed (no plan, the mission stays in planning) and taken once it is back, with the planes of every scan.
TEST_F(MissionOrchestratorTest, AThermalModelOutagePostponesThePlanStep) {
  const Eigen::Isometry3d first_world =
      PlanarPose(world_.default_start.x, world_.default_start.y, world_.default_start.yaw_rad, 1.4);
  ScanAndStore(1, first_world, Eigen::Isometry3d::Identity());
  thermal_model_->Kill();
  {
    std::unique_ptr<Orchestrator> orchestrator = NewOrchestrator(2);
    RunUntilIdle(*orchestrator);
  }
  ASSERT_EQ(store_->GetMission(mission_.mission_id())->scans_registered(), 1u);
  EXPECT_FALSE(store_->FindPlan(mission_.mission_id(), 1, v1::PHASE_STRUCTURAL).has_value());
  EXPECT_EQ(store_->GetMission(mission_.mission_id())->state(), v1::MISSION_STATE_PLANNING);
  EXPECT_FALSE(store_->LatestPlaneModel(mission_.mission_id()).has_value());

  thermal_model_->Start();
  {
    std::unique_ptr<Orchestrator> orchestrator = NewOrchestrator();
    RunUntilIdle(*orchestrator);
  }
  EXPECT_TRUE(store_->FindPlan(mission_.mission_id(), 1, v1::PHASE_STRUCTURAL).has_value());
  const std::optional<v1::PlaneModel> planes = store_->LatestPlaneModel(mission_.mission_id());
  ASSERT_TRUE(planes.has_value());
  EXPECT_EQ(planes->scan_ids_size(), 1);
  EXPECT_TRUE(HasFloorFacingUp(*planes));
}

// A mission service configured with another token than the services': every call is refused, and the work waits
// (nothing registered, the mission not failed) until it is given the right one.
TEST_F(MissionOrchestratorTest, ARefusedServiceTokenPostponesTheWorkAndFailsNothing) {
  const Eigen::Isometry3d first_world =
      PlanarPose(world_.default_start.x, world_.default_start.y, world_.default_start.yaw_rad, 1.4);
  ScanAndStore(1, first_world, Eigen::Isometry3d::Identity());
  {
    const std::string wrong_token = auth::NewToken();
    const auto channel_to = [&](const vantage::testing::ServiceProcess& service) {
      ChannelSettings settings = service.channel_settings();
      settings.bearer_token = wrong_token;
      return MakeChannel(settings);
    };
    Orchestrator orchestrator(*store_, notifier_, v1::Registration::NewStub(channel_to(*registration_)),
                              v1::Planner::NewStub(channel_to(*planner_)),
                              v1::ThermalModel::NewStub(channel_to(*thermal_model_)));
    EXPECT_FALSE(orchestrator.RunOnce()) << "a refused call does no work";
  }
  EXPECT_EQ(store_->GetMission(mission_.mission_id())->scans_registered(), 0u);
  // The step began (the mission is registering) and waits there, as for an unreachable service.
  EXPECT_EQ(store_->GetMission(mission_.mission_id())->state(), v1::MISSION_STATE_REGISTERING);

  {
    std::unique_ptr<Orchestrator> orchestrator = NewOrchestrator();
    RunUntilIdle(*orchestrator);
  }
  EXPECT_EQ(store_->GetMission(mission_.mission_id())->scans_registered(), 1u);
  EXPECT_TRUE(store_->FindPlan(mission_.mission_id(), 1, v1::PHASE_STRUCTURAL).has_value());
}

// A mission set to NDT registers each scan from the motion the robot's IMU measured (stored with the scan), so an
// odometry whose heading slipped by 40° on the way does not matter; the same scans in an ICP mission start from that
// odometry and are not merged (the gate rejects a fit that far from its prior).
TEST_F(MissionOrchestratorTest, NdtMissionRegistersFromTheImuMotionStoredWithTheScan) {
  for (const std::string method : {"ndt", "icp"}) {
    v1::MissionSettings settings;
    settings.set_horizontal_step_deg(0.5);
    settings.set_vertical_step_deg(0.5);
    settings.set_registration_method(*v1::EnumFromWord<v1::RegistrationMethod>(method));
    mission_ = store_->CreateMission(store_->RegisterRobot("sim-" + method).robot_id(), method, WithDefaults(settings));
    const Eigen::Isometry3d first_world =
        PlanarPose(world_.default_start.x, world_.default_start.y, world_.default_start.yaw_rad, 1.4);
    ScanAndStore(1, first_world, Eigen::Isometry3d::Identity());
    std::unique_ptr<Orchestrator> orchestrator = NewOrchestrator();
    RunUntilIdle(*orchestrator);
    const std::vector<v1::ScanRecord> first = store_->ListScans(mission_.mission_id());
    ASSERT_EQ(first.size(), 1u);
    const std::optional<StoredPlan> plan = store_->FindPlan(mission_.mission_id(), 1, v1::PHASE_STRUCTURAL);
    ASSERT_TRUE(plan.has_value() && !plan->plan.stop());
    const Eigen::Isometry3d world_from_mission = first_world * ToIsometry(first[0].estimated_pose()).inverse();
    const v1::Pose2D& next = plan->plan.next_pose();
    const Eigen::Isometry3d second_world = world_from_mission * PlanarPose(next.x(), next.y(), next.yaw_rad(), 1.4);

    // The odometry reports the true leg followed by a slip of 10 cm and 40°; the IMU the true leg within 3 cm / 0.05°.
    const Eigen::Isometry3d slip = PlanarPose(0.1, 0.05, 40.0 * M_PI / 180.0);
    const Eigen::Isometry3d odom_from_world = second_world * slip * second_world.inverse();
    const Eigen::Isometry3d imu_motion =
        first_world.inverse() * second_world * PlanarPose(0.03, -0.01, 0.05 * M_PI / 180.0);
    store_->TransitionMission(mission_.mission_id(), v1::MISSION_STATE_SCANNING, "robot scans");
    ScanAndStore(2, second_world, odom_from_world, imu_motion);
    RunUntilIdle(*orchestrator);

    const std::vector<v1::ScanRecord> scans = store_->ListScans(mission_.mission_id());
    ASSERT_EQ(scans.size(), 2u);
    ASSERT_TRUE(scans[1].header().has_imu_motion()) << "the IMU motion is stored with the scan";
    const Eigen::Isometry3d truth_mission = world_from_mission.inverse() * second_world;
    const Eigen::Isometry3d estimated = ToIsometry(scans[1].estimated_pose());
    std::printf("%s: scan 2 passed=%d error %.4f m %.3f deg; %s\n", method.c_str(), scans[1].quality().passed(),
                TranslationDistance(estimated, truth_mission), RotationAngleDeg(estimated, truth_mission),
                scans[1].quality().reason().c_str());
    if (method == "ndt") {
      EXPECT_TRUE(scans[1].quality().passed()) << scans[1].quality().reason();
      EXPECT_LT(TranslationDistance(estimated, truth_mission), 0.01);
      EXPECT_LT(RotationAngleDeg(estimated, truth_mission), 0.1);
    } else {
      EXPECT_FALSE(scans[1].quality().passed() && TranslationDistance(estimated, truth_mission) < 0.01)
          << "ICP from an odometry 40 deg off was not expected to land; the IMU would not be what makes NDT work";
      EXPECT_EQ(store_->GetMission(mission_.mission_id())->scans_registered(), 1u) << "nothing wrong is merged";
    }
  }
}

v1::ThermalShot EncodedShot(const drivers::ThermalImage& image, bool flat_target) {
  thermal_model::ThermalShot shot;
  shot.width_px = image.width;
  shot.height_px = image.height;
  shot.pan_deg = image.pan_deg;
  shot.tilt_deg = image.tilt_deg;
  shot.kelvin = image.kelvin;
  v1::ThermalShot encoded = EncodeThermalShot(shot, flat_target ? std::nullopt : image.true_pose_in_scanner);
  encoded.set_flat_target(flat_target);
  return encoded;
}

// The stored model's loss at a pixel (thermal_model::VignettingModel::LossK on the stored message).
double StoredLossK(const v1::Vignetting& vignetting, double u_px, double v_px) {
  const double du = u_px - vignetting.centre_u_px(), dv = v_px - vignetting.centre_v_px();
  const double r_squared = (du * du + dv * dv) / (vignetting.half_diagonal_px() * vignetting.half_diagonal_px());
  double loss = 0.0, power = r_squared;
  for (const double coefficient : vignetting.coefficients_k()) {
    loss += coefficient * power;
    power *= r_squared;
  }
  return loss;
}

// A calibration mission through the real thermal-model service: the scan of the cold targets and its shots give M;
// the robot's flat-target shot (its camera in front of a uniform plate) must give the stored calibration the camera's
// vignetting, 1.5 K at the corners here. Without that shot the stored calibration has none.
TEST_F(MissionOrchestratorTest, ACalibrationMissionStoresTheVignettingOfTheFlatTargetShot) {
  sim::World world = sim::MakeWorld("narrow", 1);
  const Eigen::Isometry3d scanner_pose = PlanarPose(1.5, 1.5, 0.0) * Eigen::Translation3d(0, 0, 1.4);
  sim::SimThermalCameraSettings camera_settings;
  camera_settings.vignetting_corner_loss_k = 1.5;
  const std::vector<std::pair<double, double>> views = {{20.0, -5.0}, {-110.0, -35.0}};  // pan, tilt
  for (const auto& [pan_deg, tilt_deg] : views) {
    sim::TargetLayout layout;
    layout.pan_deg = pan_deg;
    layout.tilt_deg = tilt_deg;
    layout.rows = layout.columns = 4;
    layout.fov_fraction = 0.6;
    sim::PlaceTargetsInView(world, scanner_pose.translation(), layout);
  }
  const sim::RayCaster caster(world.mesh);
  sim::SimScanner scanner(
      caster, [] { return Eigen::Isometry3d::Identity(); }, 7);
  drivers::ScanSettings scan_settings;
  scan_settings.horizontal_step_deg = scan_settings.vertical_step_deg = 0.2;
  scan_settings.fov_min_deg = -60;
  scan_settings.fov_max_deg = 60;
  const drivers::Scan scan = scanner.CaptureAt(scanner_pose, scan_settings);
  const std::vector<v1::PackedCloud> chunks = PackChunks(scan.points);
  sim::SimThermalCamera camera(
      world, caster, [&] { return scanner_pose; }, 11, camera_settings);
  std::map<std::uint32_t, v1::ThermalShot> target_shots;
  for (const auto& [pan_deg, tilt_deg] : views) {
    target_shots[static_cast<std::uint32_t>(target_shots.size())] = EncodedShot(camera.Shoot(pan_deg, tilt_deg), false);
  }
  const v1::ThermalShot flat_shot = EncodedShot(*camera.ShootFlatTarget(), true);

  for (const bool with_flat_target : {true, false}) {
    const v1::Robot robot = store_->RegisterRobot(with_flat_target ? "sim-flat" : "sim-no-flat");
    v1::MissionSettings settings;
    settings.set_kind(v1::MISSION_KIND_CALIBRATION);
    const v1::Mission mission = store_->CreateMission(robot.robot_id(), "calibration", WithDefaults(settings));
    std::map<std::uint32_t, v1::ThermalShot> shots = target_shots;
    if (with_flat_target) shots[static_cast<std::uint32_t>(shots.size())] = flat_shot;
    v1::ScanHeader header;
    header.set_scan_id(mission.mission_id().substr(0, 8) + "-calibration");
    header.set_robot_id(robot.robot_id());
    header.set_mission_id(mission.mission_id());
    header.set_sequence(1);
    *header.mutable_odometry_pose() = ToProto(scanner_pose, "odom");
    header.mutable_scanner()->set_scanner_height_m(1.4);
    header.set_chunk_count(static_cast<std::uint32_t>(chunks.size()));
    header.set_point_count(scan.points.size());
    header.set_thermal_shot_count(static_cast<std::uint32_t>(shots.size()));
    std::map<std::uint32_t, v1::PackedCloud> by_index;
    for (std::size_t i = 0; i < chunks.size(); ++i) by_index[static_cast<std::uint32_t>(i)] = chunks[i];
    ASSERT_TRUE(store_->StoreScan(header, by_index, shots).complete);
    std::unique_ptr<Orchestrator> orchestrator = NewOrchestrator();
    RunUntilIdle(*orchestrator);

    ASSERT_EQ(store_->GetMission(mission.mission_id())->state(), v1::MISSION_STATE_COMPLETED)
        << store_->GetMission(mission.mission_id())->stop_reason();
    const std::optional<v1::CameraCalibration> calibration = store_->LatestCalibration(robot.robot_id());
    ASSERT_TRUE(calibration.has_value());
    const double corner_k = StoredLossK(calibration->vignetting(), 0.5, 0.5);
    const double centre_k =
        StoredLossK(calibration->vignetting(), camera_settings.width_px / 2.0, camera_settings.height_px / 2.0);
    std::printf("flat target %d: %d vignetting terms, corner loss %.3f K (simulated %.3f K), centre %.3f K\n",
                with_flat_target, calibration->vignetting().coefficients_k_size(), corner_k,
                sim::VignettingLossK(camera_settings, 0, 0), centre_k);
    if (with_flat_target) {
      EXPECT_NEAR(corner_k, sim::VignettingLossK(camera_settings, 0, 0), 0.1);
      EXPECT_NEAR(centre_k, 0.0, 0.05);
    } else {
      EXPECT_EQ(calibration->vignetting().coefficients_k_size(), 0) << "no flat target, no vignetting model";
    }
  }
}

}  // namespace
}  // namespace vantage::mission
