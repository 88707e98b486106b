// The agent loop against an in-process RobotGateway that behaves like a mission service restarting: the first
// upload attempt fails with UNAVAILABLE, the first NextTask too. The agent must retry and deliver both scans intact.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <set>

#include <grpcpp/grpcpp.h>

#include <gtest/gtest.h>

#include "agent/agent.hpp"
#include "agent/step_times.hpp"
#include "sim/base/sim_base.hpp"
#include "sim/sensors/pose_keeping_scanner.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/pose_conversion.hpp"
#include "vantage/wire/thermal_shot_codec.hpp"

namespace vantage::agent {
namespace {

class FlakyGateway final : public v1::RobotGateway::Service {
 public:
  struct Received {
    v1::ScanHeader header;
    PointCloud cloud;
    std::vector<v1::ThermalShot> shots;  // in the order they came
  };

  grpc::Status RegisterRobot(grpc::ServerContext* context, const v1::RegisterRobotRequest* request,
                             v1::RegisterRobotResponse* response) override {
    Saw(*context, "RegisterRobot");
    std::lock_guard lock(mutex_);
    names_.push_back(request->name());
    response->set_robot_id("robot-1");
    return grpc::Status::OK;
  }
  grpc::Status Heartbeat(grpc::ServerContext* context, const v1::HeartbeatRequest*, v1::HeartbeatResponse*) override {
    Saw(*context, "Heartbeat");
    return grpc::Status::OK;
  }
  grpc::Status UploadScan(grpc::ServerContext* context, grpc::ServerReader<v1::UploadScanRequest>* reader,
                          v1::UploadScanResponse* response) override {
    Saw(*context, "UploadScan");
    v1::UploadScanRequest request;
    v1::ScanHeader header;
    google::protobuf::RepeatedPtrField<v1::PackedCloud> chunks;
    std::vector<v1::ThermalShot> shots;
    bool first = true;
    while (reader->Read(&request)) {
      if (first) header = request.header();
      first = false;
      if (request.has_thermal_shot()) {
        shots.push_back(request.thermal_shot());
      } else {
        *chunks.Add() = request.chunk();
      }
    }
    std::lock_guard lock(mutex_);
    if (upload_attempts_++ == 0) return grpc::Status(grpc::StatusCode::UNAVAILABLE, "restarting");
    if (header.chunk_count() != static_cast<std::uint32_t>(chunks.size())) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "chunk count mismatch");
    }
    if (header.thermal_shot_count() != shots.size()) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "thermal shot count mismatch");
    }
    received_.push_back({header, UnpackChunks(chunks), shots});
    response->set_scan_id(header.scan_id());
    response->set_chunks_stored(header.chunk_count());
    response->set_thermal_shots_stored(header.thermal_shot_count());
    response->set_complete(true);
    return grpc::Status::OK;
  }
  grpc::Status NextTask(grpc::ServerContext* context, const v1::NextTaskRequest* request, v1::Task* task) override {
    Saw(*context, "NextTask");
    std::lock_guard lock(mutex_);
    if (next_task_calls_++ == 0) return grpc::Status(grpc::StatusCode::UNAVAILABLE, "restarting");
    last_sequences_.push_back(request->last_scan_sequence());
    task->set_mission_id("mission-1");
    const std::uint32_t acknowledged = request->last_scan_sequence();
    if (acknowledged >= 2) {
      task->set_kind(v1::Task::KIND_DONE);
      return grpc::Status::OK;
    }
    task->set_kind(v1::Task::KIND_SCAN);
    task->set_scan_sequence(acknowledged + 1);
    task->mutable_scanner()->set_horizontal_step_deg(2.0);
    task->mutable_scanner()->set_vertical_step_deg(2.0);
    // The mission frame is the odometry frame shifted by (1, 0) and turned by 90°.
    *task->mutable_odom_from_mission() = ToProto(PlanarPose(1.0, 0.0, M_PI / 2), "odom");
    if (acknowledged == 1) {
      v1::Pose2D* waypoint = task->add_path();
      waypoint->set_x(0.0);
      waypoint->set_y(-1.0);  // in the odometry frame: (2, 0)
      waypoint->set_yaw_rad(0.0);
    }
    return grpc::Status::OK;
  }

  // The authorization metadata of every call, by method ("" when a call had none).
  void Saw(const grpc::ServerContext& context, const std::string& method) {
    const auto found = context.client_metadata().find("authorization");
    const std::string header =
        found == context.client_metadata().end() ? "" : std::string(found->second.data(), found->second.size());
    std::lock_guard lock(mutex_);
    authorizations_[method].insert(header);
  }

  std::mutex mutex_;
  std::map<std::string, std::set<std::string>> authorizations_;
  std::vector<std::string> names_;
  std::vector<Received> received_;
  std::vector<std::uint32_t> last_sequences_;
  int upload_attempts_ = 0;
  int next_task_calls_ = 0;
};

// A small shot whose pixel i reads 290 + k + 0.01·i K.
thermal_model::ThermalShot TestShot(int k) {
  thermal_model::ThermalShot shot;
  shot.width_px = 8;
  shot.height_px = 6;
  shot.pan_deg = 90.0 * k;
  shot.time_s = 31.0 + k;
  for (int i = 0; i < 48; ++i) shot.kelvin.push_back(static_cast<float>(290.0 + k + 0.01 * i));
  return shot;
}

TEST(AgentLoop, ScansDriveAndUploadThroughFailures) {
  FlakyGateway gateway;
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&gateway);
  const auto server = builder.BuildAndStart();
  ASSERT_GT(port, 0);

  const sim::World world = sim::MakeTwoRooms(1);
  const sim::RayCaster caster(world.mesh);
  sim::SimBase base(world, world.default_start, 1);
  sim::SimScanner scanner(
      caster, [&] { return base.TruePose(); }, 1);
  const auto directory = std::filesystem::temp_directory_path() / ("vantage_agent_loop_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  Spool spool(directory);
  StateFile state(directory / "state.txt");
  AgentSettings settings;
  settings.backoff_initial_s = 0.01;
  settings.max_idle_s = 20;
  settings.max_missions = 1;  // this fake serves one mission; its DONE ends the run
  settings.heartbeat_period_s = 0.2;
  settings.token = "vtk_robot-1-token";
  {
    Agent agent(settings, grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()),
                base, scanner, spool, state);
    EXPECT_EQ(agent.Run(), 0);
  }
  server->Shutdown();

  ASSERT_EQ(gateway.received_.size(), 2u);
  EXPECT_EQ(gateway.names_, std::vector<std::string>{"sim-1"});
  // Every call of every method carried the robot's token (a heartbeat, timed, may not have come).
  EXPECT_GE(gateway.authorizations_.size(), 3u);
  for (const auto& [method, headers] : gateway.authorizations_) {
    EXPECT_EQ(headers, std::set<std::string>{"Bearer vtk_robot-1-token"}) << method;
  }
  for (std::uint32_t i = 0; i < 2; ++i) {
    const auto& [header, cloud, shots] = gateway.received_[i];
    EXPECT_EQ(header.sequence(), i + 1);
    EXPECT_EQ(header.robot_id(), "robot-1");
    EXPECT_EQ(header.mission_id(), "mission-1");
    EXPECT_EQ(header.point_count(), cloud.size());
    EXPECT_EQ(cloud.size(), 180u * 76u);  // 2° steps over 360° × (−60…90°), all rays hit inside the rooms
    EXPECT_DOUBLE_EQ(header.scanner().horizontal_step_deg(), 2.0);
    EXPECT_DOUBLE_EQ(header.scanner().fov_min_deg(), -60.0);
    EXPECT_DOUBLE_EQ(header.scanner().scanner_height_m(), 1.4);
    EXPECT_EQ(header.true_pose().frame(), "world");
    EXPECT_EQ(header.odometry_pose().frame(), "odom");
    EXPECT_NEAR(header.odometry_pose().z(), 1.4, 1e-12);
  }
  EXPECT_NE(gateway.received_[0].header.scan_id(), gateway.received_[1].header.scan_id());
  // The second scan was taken after driving to odometry (2, 0): the waypoint (0, −1) mapped through odom_from_mission.
  EXPECT_NEAR(gateway.received_[1].header.odometry_pose().x(), 2.0, 1e-9);
  EXPECT_NEAR(gateway.received_[1].header.odometry_pose().y(), 0.0, 1e-9);
  // The true pose is where the base really is: the start plus 2 m forward plus the leg's error, at most 40 cm (less
  // where the full error would have run the footprint into furniture; sim_base_test checks 20–40 cm in the open).
  const Eigen::Isometry3d truth = ToIsometry(gateway.received_[1].header.true_pose());
  const Eigen::Isometry3d commanded = drivers::ScannerPoseOnBase(
      PlanarPose(world.default_start.x, world.default_start.y, world.default_start.yaw_rad) * PlanarPose(2.0, 0, 0),
      1.4);
  EXPECT_GT(TranslationDistance(truth, commanded), 0.01);
  EXPECT_LE(TranslationDistance(truth, commanded), 0.4 + 1e-9);
  EXPECT_EQ(gateway.last_sequences_.back(), 2u);
  EXPECT_TRUE(spool.Pending().empty());
  EXPECT_EQ(StateFile(directory / "state.txt").Get("robot_id"), "robot-1");
  std::filesystem::remove_all(directory);
}

TEST(AgentLoop, RestartUploadsTheSpooledScanFirstAndKeepsTheRobotId) {
  FlakyGateway gateway;
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&gateway);
  const auto server = builder.BuildAndStart();

  const auto directory =
      std::filesystem::temp_directory_path() / ("vantage_agent_restart_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  Spool spool(directory);
  // What the previous run left: its robot id, and scan 1 taken but never acknowledged.
  StateFile state(directory / "state.txt");
  state.Set("robot_id", "robot-1");
  state.Save();
  PointCloud cloud;
  for (int i = 0; i < 500; ++i) cloud.points.emplace_back(1.0 + i * 0.001, 2.0, 0.5);
  SpooledScan pending;
  pending.chunks = PackChunks(cloud);
  pending.header.set_scan_id("spooled-before-the-restart");
  pending.header.set_robot_id("robot-1");
  pending.header.set_mission_id("mission-1");
  pending.header.set_sequence(1);
  pending.header.set_chunk_count(static_cast<std::uint32_t>(pending.chunks.size()));
  pending.header.set_point_count(cloud.size());
  for (int k = 0; k < 2; ++k) pending.thermal_shots.push_back(EncodeThermalShot(TestShot(k)));
  pending.header.set_thermal_shot_count(2);
  spool.Write(pending);

  const sim::World world = sim::MakeTwoRooms(1);
  const sim::RayCaster caster(world.mesh);
  sim::SimBase base(world, world.default_start, 1);
  sim::SimScanner scanner(
      caster, [&] { return base.TruePose(); }, 1);
  AgentSettings settings;
  settings.backoff_initial_s = 0.01;
  settings.max_idle_s = 20;
  settings.max_missions = 1;  // this fake serves one mission; its DONE ends the run
  {
    Agent agent(settings, grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()),
                base, scanner, spool, state);
    EXPECT_EQ(agent.Run(), 0);
  }
  server->Shutdown();

  EXPECT_TRUE(gateway.names_.empty());  // the stored robot id was kept, no second registration
  ASSERT_EQ(gateway.received_.size(), 2u);
  EXPECT_EQ(gateway.received_[0].header.scan_id(), "spooled-before-the-restart");
  EXPECT_EQ(gateway.received_[0].cloud.size(), 500u);
  // Its thermal shots came back from the disk with it, value for value.
  ASSERT_EQ(gateway.received_[0].shots.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const thermal_model::ThermalShot sent = TestShot(k);
    const thermal_model::ThermalShot shot = DecodeThermalShot(gateway.received_[0].shots[static_cast<std::size_t>(k)]);
    EXPECT_EQ(shot.pan_deg, sent.pan_deg);
    EXPECT_EQ(shot.time_s, sent.time_s);
    ASSERT_EQ(shot.kelvin.size(), sent.kelvin.size());
    for (std::size_t i = 0; i < sent.kelvin.size(); ++i) EXPECT_NEAR(shot.kelvin[i], sent.kelvin[i], 0.006);
  }
  EXPECT_EQ(gateway.received_[1].header.sequence(), 2u);
  EXPECT_TRUE(gateway.received_[1].shots.empty());  // this robot has no camera
  EXPECT_TRUE(spool.Pending().empty());
  std::filesystem::remove_all(directory);
}

TEST(AgentLoop, APresetReplacesTheTaskStepsAndStepTimesAreTheSimulatedOnes) {
  FlakyGateway gateway;
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&gateway);
  const auto server = builder.BuildAndStart();

  const sim::World world = sim::MakeTwoRooms(1);
  const sim::RayCaster caster(world.mesh);
  sim::SimBase base(world, world.default_start, 1);
  sim::SimScanner scanner(
      caster, [&] { return base.TruePose(); }, 1);
  const auto directory =
      std::filesystem::temp_directory_path() / ("vantage_agent_preset_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  Spool spool(directory);
  StateFile state(directory / "state.txt");
  AgentSettings settings;
  settings.backoff_initial_s = 0.01;
  settings.max_idle_s = 20;
  settings.max_missions = 1;                                      // this fake serves one mission; its DONE ends the run
  settings.preset = drivers::ResolutionPreset::kOneThirtySecond;  // the task asks for 2° steps
  settings.step_times_path = directory / "step_times.csv";
  {
    Agent agent(settings, grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()),
                base, scanner, spool, state);
    EXPECT_EQ(agent.Run(), 0);
  }
  server->Shutdown();

  drivers::ScanSettings expected = drivers::WithPreset({}, drivers::ResolutionPreset::kOneThirtySecond);
  ASSERT_EQ(gateway.received_.size(), 2u);
  for (const auto& [header, cloud, shots] : gateway.received_) {
    EXPECT_DOUBLE_EQ(header.scanner().horizontal_step_deg(), 0.28125);
    EXPECT_DOUBLE_EQ(header.scanner().vertical_step_deg(), 0.28125);
    EXPECT_EQ(cloud.size(), sim::SweepDirections(expected).size());  // every ray hits inside the rooms
  }
  const std::vector<StepTimes> steps = ReadStepTimes(settings.step_times_path);
  ASSERT_EQ(steps.size(), 2u);
  for (const StepTimes& step : steps) EXPECT_DOUBLE_EQ(step.scan_s, 30.0);  // BIMBot's 30 s at 1/32
  EXPECT_EQ(steps[0].drive_s, 0.0);
  // The second leg as odometry measured it: 2 m; in time, at most 2 m at 0.4 m/s plus turning a quarter there and back
  // at 30°/s (less when the base stopped short).
  EXPECT_NEAR(steps[1].drive_m, 2.0, 1e-9);
  EXPECT_GT(steps[1].drive_s, 0.0);
  EXPECT_LE(steps[1].drive_s, 2.0 / 0.4 + 2 * 90.0 / 30.0);
  EXPECT_EQ(steps[1].scan_id, gateway.received_[1].header.scan_id());
  std::filesystem::remove_all(directory);
}

TEST(AgentLoop, EachScanCarriesItsThermalSweepThroughAFailedUpload) {
  FlakyGateway gateway;  // the first upload fails: the scan and its shots are re-sent from the spool
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&gateway);
  const auto server = builder.BuildAndStart();

  const sim::World world = sim::MakeTwoRooms(1);
  const sim::RayCaster caster(world.mesh);
  sim::SimBase base(world, world.default_start, 1);
  sim::SimScanner sim_scanner(
      caster, [&] { return base.TruePose(); }, 1);
  sim::PoseKeepingScanner scanner(sim_scanner);
  sim::SimThermalCameraSettings camera_settings;
  camera_settings.width_px = 32;
  camera_settings.height_px = 24;
  camera_settings.noise_sigma_k = 0.0;  // so a second camera renders the same pixels from the header's true pose
  sim::SimThermalCamera camera(
      world, caster, [&] { return scanner.LastPoseWorld(); }, 1, camera_settings);
  const auto directory =
      std::filesystem::temp_directory_path() / ("vantage_agent_thermal_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  Spool spool(directory);
  StateFile state(directory / "state.txt");
  AgentSettings settings;
  settings.backoff_initial_s = 0.01;
  settings.max_idle_s = 20;
  settings.max_missions = 1;  // this fake serves one mission; its DONE ends the run
  settings.thermal.shots = 4;
  settings.thermal.tilt_deg = 10.0;
  settings.thermal.seconds_per_shot_s = 2.0;
  settings.sim_camera = camera_settings;
  settings.step_times_path = directory / "step_times.csv";
  {
    Agent agent(settings, grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()),
                base, scanner, spool, state, {}, nullptr, &camera);
    EXPECT_EQ(agent.Run(), 0);
  }
  server->Shutdown();

  EXPECT_EQ(gateway.upload_attempts_, 3);
  ASSERT_EQ(gateway.received_.size(), 2u);
  const std::vector<StepTimes> steps = ReadStepTimes(settings.step_times_path);
  ASSERT_EQ(steps.size(), 2u);
  sim::SimThermalCamera reference(
      world, caster, [] { return Eigen::Isometry3d::Identity(); }, 1, camera_settings);
  for (std::size_t s = 0; s < 2; ++s) {
    const auto& [header, cloud, shots] = gateway.received_[s];
    EXPECT_EQ(header.thermal_shot_count(), 4u);
    ASSERT_EQ(shots.size(), 4u);
    const Eigen::Isometry3d scanner_pose = ToIsometry(header.true_pose());
    for (std::size_t k = 0; k < 4; ++k) {
      const thermal_model::ThermalShot shot = DecodeThermalShot(shots[k]);
      EXPECT_DOUBLE_EQ(shot.pan_deg, 90.0 * static_cast<double>(k));
      EXPECT_DOUBLE_EQ(shot.tilt_deg, 10.0);
      // After the scan, the head turns and settles before each shot.
      EXPECT_NEAR(shot.time_s, steps[s].scan_s + 2.0 * static_cast<double>(k + 1), 1e-3);
      ASSERT_EQ(shot.width_px, 32);
      ASSERT_EQ(shot.height_px, 24);
      // The pixels are the camera's at the scan's true pose, to the codec's 0.01 K steps.
      const drivers::ThermalImage truth = reference.ShootAt(scanner_pose, shot.pan_deg, shot.tilt_deg);
      double largest_error_k = 0.0;
      for (std::size_t i = 0; i < shot.kelvin.size(); ++i)
        largest_error_k = std::max(largest_error_k, std::abs(double{shot.kelvin[i]} - double{truth.kelvin[i]}));
      EXPECT_LE(largest_error_k, 0.0051);
      const auto pose = TruePoseInScanner(shots[k]);
      ASSERT_TRUE(pose.has_value());
      EXPECT_LT((pose->matrix() - truth.true_pose_in_scanner->matrix()).norm(), 1e-9);
    }
  }
  EXPECT_TRUE(spool.Pending().empty());
  std::filesystem::remove_all(directory);
}

// A mission service whose task the robot cannot carry out (as a hostile or broken cloud could send): the agent must
// refuse it before it drives or scans, end the mission through the fleet API, and serve on.
class RefusedTaskCloud final : public v1::RobotGateway::Service, public v1::Fleet::Service {
 public:
  explicit RefusedTaskCloud(std::function<void(v1::Task&)> spoil) : spoil_(std::move(spoil)) {}

  grpc::Status RegisterRobot(grpc::ServerContext*, const v1::RegisterRobotRequest*,
                             v1::RegisterRobotResponse* response) override {
    response->set_robot_id("robot-1");
    return grpc::Status::OK;
  }
  grpc::Status Heartbeat(grpc::ServerContext*, const v1::HeartbeatRequest*, v1::HeartbeatResponse*) override {
    return grpc::Status::OK;
  }
  grpc::Status UploadScan(grpc::ServerContext*, grpc::ServerReader<v1::UploadScanRequest>*,
                          v1::UploadScanResponse*) override {
    ++uploads_;
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "no scan was asked for");
  }
  grpc::Status NextTask(grpc::ServerContext*, const v1::NextTaskRequest*, v1::Task* task) override {
    std::lock_guard lock(mutex_);
    task->set_mission_id("mission-1");
    if (!aborted_.empty()) {
      task->set_kind(v1::Task::KIND_DONE);
      return grpc::Status::OK;
    }
    task->set_kind(v1::Task::KIND_SCAN);
    task->set_scan_sequence(1);
    task->mutable_scanner()->set_horizontal_step_deg(2.0);
    task->mutable_scanner()->set_vertical_step_deg(2.0);
    spoil_(*task);
    return grpc::Status::OK;
  }
  grpc::Status AbortMission(grpc::ServerContext*, const v1::GetMissionRequest* request, v1::Mission* mission) override {
    std::lock_guard lock(mutex_);
    aborted_.push_back(request->mission_id());
    mission->set_mission_id(request->mission_id());
    mission->set_state(v1::MISSION_STATE_ABORTED);
    return grpc::Status::OK;
  }

  std::function<void(v1::Task&)> spoil_;
  std::mutex mutex_;
  std::vector<std::string> aborted_;
  std::atomic<int> uploads_ = 0;
};

TEST(AgentLoop, ATaskTheRobotCannotCarryOutEndsItsMissionBeforeAnythingMoves) {
  const std::vector<std::pair<std::string, std::function<void(v1::Task&)>>> spoilers = {
      {"a 0.001 deg step", [](v1::Task& task) { task.mutable_scanner()->set_horizontal_step_deg(0.001); }},
      {"a NaN step", [](v1::Task& task) { task.mutable_scanner()->set_vertical_step_deg(std::nan("")); }},
      // Each within its range, together 18,000 x 7,501 = 135 M rays.
      {"0.02 deg steps",
       [](v1::Task& task) {
         task.mutable_scanner()->set_horizontal_step_deg(0.02);
         task.mutable_scanner()->set_vertical_step_deg(0.02);
       }},
      {"a NaN waypoint",
       [](v1::Task& task) {
         task.add_path()->set_x(1.0);
         task.add_path()->set_y(std::nan(""));
       }},
      {"an infinite frame", [](v1::Task& task) { task.mutable_odom_from_mission()->set_x(INFINITY); }},
  };
  for (const auto& [name, spoil] : spoilers) {
    RefusedTaskCloud cloud(spoil);
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.RegisterService(static_cast<v1::RobotGateway::Service*>(&cloud));
    builder.RegisterService(static_cast<v1::Fleet::Service*>(&cloud));
    const auto server = builder.BuildAndStart();
    ASSERT_GT(port, 0);

    const sim::World world = sim::MakeTwoRooms(1);
    const sim::RayCaster caster(world.mesh);
    sim::SimBase base(world, world.default_start, 1);
    sim::SimScanner scanner(
        caster, [&] { return base.TruePose(); }, 1);
    const auto directory =
        std::filesystem::temp_directory_path() / ("vantage_agent_refused_" + std::to_string(::getpid()));
    std::filesystem::remove_all(directory);
    Spool spool(directory);
    StateFile state(directory / "state.txt");
    AgentSettings settings;
    settings.backoff_initial_s = 0.01;
    settings.max_idle_s = 10;
    settings.max_missions = 1;
    const Eigen::Isometry3d start = base.OdometryPose();
    {
      Agent agent(settings,
                  grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()), base,
                  scanner, spool, state);
      EXPECT_EQ(agent.Run(), 0) << name << ": the mission ended, the agent served on to its DONE";
    }
    server->Shutdown();
    EXPECT_EQ(cloud.aborted_, std::vector<std::string>{"mission-1"}) << name;
    EXPECT_EQ(cloud.uploads_, 0) << name;
    EXPECT_TRUE(spool.Pending().empty()) << name;
    EXPECT_TRUE(base.OdometryPose().isApprox(start)) << name << ": the base did not move";
    std::filesystem::remove_all(directory);
  }
}

}  // namespace
}  // namespace vantage::agent
