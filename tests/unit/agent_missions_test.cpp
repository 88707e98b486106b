// A fleet robot serves one mission after another: the demo's thermal run is a calibration mission (one scan of the
// targets), then the scanning mission, for the same agent process. Against an in-process RobotGateway that answers as
// the mission service does (the robot's latest mission; once the robot says it finished that one, WAIT until the next
// is created), the agent must take the second mission's scans after the first mission's DONE instead of exiting.
#include <algorithm>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "agent/agent.hpp"
#include "sim/base/sim_base.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::agent {
namespace {

class TwoMissionGateway final : public v1::RobotGateway::Service {
 public:
  struct Mission {
    std::string id;
    std::uint32_t scans;  // the mission ends once this many scans are stored
    std::uint32_t stored = 0;
  };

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
    std::uint32_t chunks = 0;
    bool first = true;
    while (reader->Read(&request)) {
      if (first) header = request.header();
      first = false;
      if (request.has_chunk()) ++chunks;
    }
    std::lock_guard lock(mutex_);
    Mission& mission = missions_[current_];
    if (header.mission_id() != mission.id || header.sequence() != mission.stored + 1 ||
        chunks != header.chunk_count()) {
      return grpc::Status(grpc::StatusCode::FAILED_PRECONDITION, "not the scan the current mission expects");
    }
    ++mission.stored;
    uploads_.push_back(header);
    response->set_scan_id(header.scan_id());
    response->set_chunks_stored(chunks);
    response->set_complete(true);
    return grpc::Status::OK;
  }
  grpc::Status NextTask(grpc::ServerContext*, const v1::NextTaskRequest* request, v1::Task* task) override {
    std::lock_guard lock(mutex_);
    finished_ids_.push_back(request->finished_mission_id());
    // The operator creates the next mission once the robot is done with the first (vantage-ctl calibrate returns,
    // then create-mission): from then on it is the robot's latest.
    if (missions_[current_].stored == missions_[current_].scans &&
        request->finished_mission_id() == missions_[current_].id && current_ + 1 < missions_.size()) {
      ++current_;
    }
    const Mission& mission = missions_[current_];
    task->set_mission_id(mission.id);
    if (mission.stored < mission.scans) {
      task->set_kind(v1::Task::KIND_SCAN);
      task->set_scan_sequence(mission.stored + 1);
      task->mutable_scanner()->set_horizontal_step_deg(4.0);
      task->mutable_scanner()->set_vertical_step_deg(4.0);
    } else if (request->finished_mission_id() == mission.id) {
      task->set_kind(v1::Task::KIND_WAIT);  // the robot knows; nothing newer yet
    } else {
      task->set_kind(v1::Task::KIND_DONE);
    }
    return grpc::Status::OK;
  }

  std::mutex mutex_;
  std::vector<Mission> missions_ = {{"calibration-1", 1}, {"mission-2", 2}};
  std::size_t current_ = 0;
  std::vector<v1::ScanHeader> uploads_;
  std::vector<std::string> finished_ids_;  // what each NextTask said the robot had finished
};

TEST(AgentMissions, TakesTheNextMissionAfterTheFirstIsDone) {
  TwoMissionGateway gateway;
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
  const auto directory =
      std::filesystem::temp_directory_path() / ("vantage_agent_missions_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  Spool spool(directory);
  StateFile state(directory / "state.txt");
  AgentSettings settings;
  settings.backoff_initial_s = 0.01;
  settings.max_idle_s = 20;
  settings.heartbeat_period_s = 0.2;
  settings.max_missions = 2;
  {
    Agent agent(settings, grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()),
                base, scanner, spool, state);
    EXPECT_EQ(agent.Run(), 0) << "both missions done";
  }
  server->Shutdown();

  ASSERT_EQ(gateway.uploads_.size(), 3u) << "the calibration mission's scan, then the mission's two";
  EXPECT_EQ(gateway.uploads_[0].mission_id(), "calibration-1");
  EXPECT_EQ(gateway.uploads_[0].sequence(), 1u);
  for (std::size_t i = 1; i < 3; ++i) {
    EXPECT_EQ(gateway.uploads_[i].mission_id(), "mission-2");
    EXPECT_EQ(gateway.uploads_[i].sequence(), i);
  }
  EXPECT_NE(gateway.uploads_[1].scan_id(), gateway.uploads_[0].scan_id());
  // Before the first DONE the robot had finished nothing; after it, every call named the calibration mission.
  const std::vector<std::string> expected = {"", "", "calibration-1", "calibration-1", "calibration-1"};
  EXPECT_EQ(gateway.finished_ids_, expected);
  std::filesystem::remove_all(directory);
}

TEST(AgentMissions, SettingsRefuseANegativeMissionCount) {
  AgentSettings settings;
  settings.max_missions = -1;
  const std::optional<std::string> error = settings.Validate();
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("max_missions is -1"), std::string::npos) << *error;
}

}  // namespace
}  // namespace vantage::agent
