#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include "mission/lib/change_notifier.hpp"
#include "mission/lib/mission_settings.hpp"
#include "mission/store/store.hpp"
#include "vantage/auth/authenticator.hpp"
#include "vantage/v1/robot_gateway.grpc.pb.h"
#include "vantage/wire/codec.hpp"

namespace vantage::mission {

// Explicit limits on what one upload may hold (DESIGN §7). Breaking one is INVALID_ARGUMENT, not the retryable
// RESOURCE_EXHAUSTED: such a scan will never be taken, so the robot must set it aside rather than send it again.
struct UploadLimits {
  std::uint32_t max_points_per_chunk = 1u << 20;
  std::uint32_t max_chunks_per_scan = 4096;
  std::uint64_t max_points_per_scan = kMaxScanPoints;
  // The bytes of one upload's messages: a scan goes to registration, nbv and thermal-model in one message of at most
  // 64 MiB, so a larger one would be acknowledged and then fail the mission.
  std::uint64_t max_bytes_per_scan = 56ull << 20;
  std::uint32_t max_thermal_shots_per_scan = 360;        // a shot per degree of pan
  std::uint64_t max_pixels_per_thermal_shot = 1u << 21;  // 2 Mpx; a FLIR A65 is 0.33 Mpx
  // A robot uploads one scan at a time (its spool sends in order); two leave room for a retry whose first stream has
  // not yet been seen to drop. More would let one robot's streams take the server's threads and memory.
  std::uint32_t max_concurrent_uploads_per_robot = 2;
};

struct RobotGatewaySettings {
  UploadLimits limits;
  std::chrono::milliseconds max_long_poll{10000};
  std::chrono::milliseconds poll_interval{200};  // how often a long poll re-reads the database (other replicas)
  MissionDefaults defaults;
};

// The edge agent's API: registration, heartbeats, durable scan upload, and the long-polled next task. Every call
// needs a robot's token, and the robot is the token's: a robot id in a message must be that one (or empty), else
// PERMISSION_DENIED. An admin may register robots by name.
class RobotGateway final : public v1::RobotGateway::Service {
 public:
  RobotGateway(Store& store, ChangeNotifier& notifier, const auth::Authenticator& authenticator,
               RobotGatewaySettings settings = {});

  grpc::Status RegisterRobot(grpc::ServerContext* context, const v1::RegisterRobotRequest* request,
                             v1::RegisterRobotResponse* response) override;
  grpc::Status Heartbeat(grpc::ServerContext* context, const v1::HeartbeatRequest* request,
                         v1::HeartbeatResponse* response) override;
  grpc::Status UploadScan(grpc::ServerContext* context, grpc::ServerReader<v1::UploadScanRequest>* reader,
                          v1::UploadScanResponse* response) override;
  grpc::Status NextTask(grpc::ServerContext* context, const v1::NextTaskRequest* request, v1::Task* response) override;

 private:
  // Checks the header against the mission and what is stored; OK with `already_complete` for a re-sent scan.
  grpc::Status CheckHeader(const v1::ScanHeader& header, bool& already_complete, v1::UploadScanResponse& response);
  // Decodes one chunk fully (CRC, size, finite coordinates) and checks it against the limits.
  grpc::Status CheckChunk(const v1::ScanHeader& header, const v1::UploadScanRequest& message,
                          std::uint64_t& points_so_far) const;
  // Decodes one thermal shot fully (size, CRC, every value) and checks it against the header and the limits.
  grpc::Status CheckThermalShot(const v1::ScanHeader& header, const v1::UploadScanRequest& message) const;
  // What the robot should do now, without waiting; KIND_WAIT when the mission is busy, or when the robot's latest
  // mission is the one it says it finished (it waits for its next mission).
  v1::Task CurrentTask(const std::string& robot_id, const std::string& finished_mission_id);
  // One of the robot's concurrent upload slots (max_concurrent_uploads_per_robot); false when all are taken.
  bool TakeUploadSlot(const std::string& robot_id);
  void GiveBackUploadSlot(const std::string& robot_id);

  Store& store_;
  ChangeNotifier& notifier_;
  const auth::Authenticator& authenticator_;
  RobotGatewaySettings settings_;
  std::mutex uploads_mutex_;
  std::map<std::string, std::uint32_t> uploads_in_progress_;  // per robot id
};

}  // namespace vantage::mission
