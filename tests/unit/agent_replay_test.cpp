// The agent loop on the replay drivers with the real KITTI pair: an in-process RobotGateway (and Fleet, for ending a
// mission) stands in for the mission service. The uploaded scans must be the recorded files with their priors, and a
// mission that asks for more scans than were recorded must end once the recordings run out.
#include <filesystem>
#include <fstream>
#include <mutex>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "agent/agent.hpp"
#include "agent/step_times.hpp"
#include "replay/pose_prior.hpp"
#include "replay/replay_drivers.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/wire/codec.hpp"
#include "vantage/wire/ply.hpp"
#include "vantage/wire/pose_conversion.hpp"

namespace vantage::agent {
namespace {

namespace fs = std::filesystem;

const std::string kKitti = "../shared/data/kitti_pair";
constexpr double kMastM = 1.73;  // KITTI's lidar height

// Asks for a scan until `scans_wanted` are acknowledged (0: never stops), like a planner that will not stop.
class ReplayGateway final : public v1::RobotGateway::Service {
 public:
  explicit ReplayGateway(std::uint32_t scans_wanted) : scans_wanted_(scans_wanted) {}

  grpc::Status RegisterRobot(grpc::ServerContext*, const v1::RegisterRobotRequest*,
                             v1::RegisterRobotResponse* response) override {
    response->set_robot_id("robot-1");
    return grpc::Status::OK;
  }
  grpc::Status Heartbeat(grpc::ServerContext*, const v1::HeartbeatRequest*, v1::HeartbeatResponse*) override {
    return grpc::Status::OK;
  }
  grpc::Status UploadScan(grpc::ServerContext*, grpc::ServerReader<v1::UploadScanRequest>* reader,
                          v1::UploadScanResponse* response) override {
    v1::UploadScanRequest request;
    v1::ScanHeader header;
    google::protobuf::RepeatedPtrField<v1::PackedCloud> chunks;
    for (bool first = true; reader->Read(&request); first = false) {
      if (first) header = request.header();
      *chunks.Add() = request.chunk();
    }
    std::lock_guard lock(mutex_);
    received_.push_back({header, UnpackChunks(chunks)});
    response->set_scan_id(header.scan_id());
    response->set_chunks_stored(header.chunk_count());
    response->set_complete(true);
    return grpc::Status::OK;
  }
  grpc::Status NextTask(grpc::ServerContext*, const v1::NextTaskRequest* request, v1::Task* task) override {
    std::lock_guard lock(mutex_);
    task->set_mission_id("mission-1");
    const std::uint32_t acknowledged = request->last_scan_sequence();
    if (aborted_ || (scans_wanted_ > 0 && acknowledged >= scans_wanted_)) {
      task->set_kind(v1::Task::KIND_DONE);
      return grpc::Status::OK;
    }
    task->set_kind(v1::Task::KIND_SCAN);
    task->set_scan_sequence(acknowledged + 1);
    task->mutable_scanner()->set_horizontal_step_deg(0.25);
    task->mutable_scanner()->set_scanner_height_m(1.4);  // what a mission asks; a recording cannot change it
    *task->mutable_odom_from_mission() = ToProto(Eigen::Isometry3d::Identity(), "odom");
    if (acknowledged > 0) {
      v1::Pose2D* waypoint = task->add_path();  // somewhere; the replay base goes to the next recording anyway
      waypoint->set_x(3.0);
      waypoint->set_y(1.0);
    }
    return grpc::Status::OK;
  }

  struct Received {
    v1::ScanHeader header;
    PointCloud cloud;
  };
  std::mutex mutex_;
  std::uint32_t scans_wanted_;
  std::vector<Received> received_;
  bool aborted_ = false;
};

class AbortingFleet final : public v1::Fleet::Service {
 public:
  explicit AbortingFleet(ReplayGateway& gateway) : gateway_(gateway) {}
  grpc::Status AbortMission(grpc::ServerContext*, const v1::GetMissionRequest* request, v1::Mission* mission) override {
    std::lock_guard lock(gateway_.mutex_);
    aborted_ids_.push_back(request->mission_id());
    gateway_.aborted_ = true;
    mission->set_mission_id(request->mission_id());
    mission->set_state(v1::MISSION_STATE_ABORTED);
    return grpc::Status::OK;
  }
  ReplayGateway& gateway_;
  std::vector<std::string> aborted_ids_;
};

std::string CsvRow(const std::string& scan, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const Eigen::Vector3d t = pose.translation();
  char row[256];
  std::snprintf(row, sizeof row, "%s,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f\n", scan.c_str(), t.x(), t.y(), t.z(),
                q.w(), q.x(), q.y(), q.z());
  return row;
}

struct ReplayRun {
  std::vector<ReplayGateway::Received> received;
  std::vector<std::string> aborted;
  std::vector<StepTimes> steps;
  int exit_code = -1;
  Eigen::Isometry3d source_prior;
};

// Replays target then source (prior 0.3 m and 2° off the truth) against a gateway wanting `scans_wanted` scans.
ReplayRun ReplayKitti(std::uint32_t scans_wanted, const std::string& name) {
  const fs::path directory = fs::temp_directory_path() / ("vantage_agent_replay_" + name + std::to_string(::getpid()));
  fs::remove_all(directory);
  fs::create_directories(directory);
  ReplayRun run;
  const Eigen::Isometry3d offset =
      Eigen::Translation3d(0.2, -0.2, 0.1) * Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  run.source_prior = offset * replay::ReadPoseFile(kKitti + "/T_target_source.txt");
  std::ofstream(directory / "priors.csv")
      << "scan,x,y,z,qw,qx,qy,qz\n"
      << CsvRow("target", Eigen::Isometry3d::Identity()) << CsvRow("source", run.source_prior);

  ReplayGateway gateway(scans_wanted);
  AbortingFleet fleet(gateway);
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&gateway);
  builder.RegisterService(&fleet);
  const auto server = builder.BuildAndStart();
  EXPECT_GT(port, 0);

  replay::ReplaySession session({kKitti, (directory / "priors.csv").string(), kMastM});
  replay::ReplayScanner scanner(session);
  replay::ReplayBase base(session);
  Spool spool(directory / "spool");
  StateFile state(directory / "spool" / "state.txt");
  AgentSettings settings;
  settings.backoff_initial_s = 0.01;
  settings.max_idle_s = 20;
  settings.max_missions = 1;  // this fake serves one mission; its DONE ends the run
  settings.heartbeat_period_s = 0.2;
  settings.scanner_height_m = kMastM;
  settings.step_times_path = directory / "step_times.csv";
  {
    Agent agent(settings, grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()),
                base, scanner, spool, state);
    run.exit_code = agent.Run();
  }
  server->Shutdown();
  EXPECT_TRUE(spool.Pending().empty());
  run.received = gateway.received_;
  run.aborted = fleet.aborted_ids_;
  run.steps = ReadStepTimes(settings.step_times_path);
  fs::remove_all(directory);
  return run;
}

TEST(AgentReplay, UploadsTheRecordedScansWithTheirPriors) {
  const ReplayRun run = ReplayKitti(2, "done");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(run.aborted.empty());  // the mission ended by itself
  ASSERT_EQ(run.received.size(), 2u);
  const char* files[] = {"target.ply", "source.ply"};
  const Eigen::Isometry3d priors[] = {Eigen::Isometry3d::Identity(), run.source_prior};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& [header, cloud] = run.received[i];
    EXPECT_EQ(header.sequence(), i + 1);
    const PointCloud file = ReadPly(kKitti + "/" + files[i]);
    EXPECT_EQ(header.point_count(), file.size());
    // The codec quantizes to 0.1 mm; every point arrives where the file has it, in its order.
    ASSERT_EQ(cloud.size(), file.size());
    double worst_m = 0.0;
    for (std::size_t p = 0; p < cloud.size(); ++p)
      worst_m = std::max(worst_m, (cloud.points[p] - file.points[p]).norm());
    EXPECT_LT(worst_m, 1e-4) << files[i];
    // The prior as recorded: the mast height the task asked for (1.4 m) does not move a recording.
    const Eigen::Isometry3d odometry = ToIsometry(header.odometry_pose());
    EXPECT_LT(TranslationDistance(odometry, priors[i]), 1e-6) << files[i];
    EXPECT_LT(RotationAngleDeg(odometry, priors[i]), 1e-4) << files[i];
    EXPECT_DOUBLE_EQ(header.scanner().scanner_height_m(), kMastM);
    EXPECT_FALSE(header.has_true_pose());  // a real recording has no ground truth unless the archive gives one
  }
  ASSERT_EQ(run.steps.size(), 2u);
  EXPECT_EQ(run.steps[0].drive_m, 0.0);  // the first scan is taken where the recording starts
  EXPECT_NEAR(run.steps[1].drive_m, run.source_prior.translation().head<2>().norm(), 1e-5);
  EXPECT_EQ(run.steps[1].points, run.received[1].cloud.size());
  EXPECT_EQ(run.steps[1].scan_id, run.received[1].header.scan_id());
}

TEST(AgentReplay, EndsTheMissionWhenTheRecordingsRunOut) {
  const ReplayRun run = ReplayKitti(0, "exhausted");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.received.size(), 2u);  // both recordings, nothing invented after them
  EXPECT_EQ(run.aborted, std::vector<std::string>{"mission-1"});
  EXPECT_EQ(run.steps.size(), 2u);
}

}  // namespace
}  // namespace vantage::agent
