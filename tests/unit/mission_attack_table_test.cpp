// Hostile input against the live mission service (its binary, a real PostgreSQL, gRPC and REST on loopback): each row
// of the table is one attack with its documented answer, and after each the database is byte-for-byte what it was
// (pg_dump before and after). The table is printed with what every row got.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <grpcpp/grpcpp.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "support/database/test_database.hpp"
#include "support/http_exchange.hpp"
#include "support/service_process.hpp"
#include "vantage/v1/fleet.grpc.pb.h"
#include "vantage/v1/robot_gateway.grpc.pb.h"
#include "vantage/wire/codec.hpp"

namespace vantage {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string CodeName(const grpc::Status& status) {
  static const std::array<const char*, 17> kNames = {
      "OK",        "CANCELLED",      "UNKNOWN",           "INVALID_ARGUMENT",   "DEADLINE_EXCEEDED",
      "NOT_FOUND", "ALREADY_EXISTS", "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION",
      "ABORTED",   "OUT_OF_RANGE",   "UNIMPLEMENTED",     "INTERNAL",           "UNAVAILABLE",
      "DATA_LOSS", "UNAUTHENTICATED"};
  const int code = static_cast<int>(status.error_code());
  return code >= 0 && code < static_cast<int>(kNames.size()) ? kNames[static_cast<std::size_t>(code)] : "?";
}

std::string RunCommand(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "cannot run " + command;
  std::array<char, 65536> buffer{};
  for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  if (status != 0) ADD_FAILURE() << command << " exited with " << status;
  return output;
}

// A plain socket to the HTTP side, for the attacks that are about the connection itself.
int Connect(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  const timeval timeout{.tv_sec = 5, .tv_usec = 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

int StatusOfReply(int fd) {
  char buffer[512];
  const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
  if (n < 12 || std::strncmp(buffer, "HTTP/1.1 ", 9) != 0) return 0;
  return std::atoi(std::string(buffer + 9, 3).c_str());
}

struct Attack {
  std::string name;
  std::string expected;
  std::function<std::string()> run;  // what the stack answered, in the form of `expected`
};

class AttackTable : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    database_url_ = new std::string(mission::testing::TestDatabaseUrl());
    mission::testing::ResetTestDatabase(*database_url_);
    http_port_ = testing::FreePort();
    token_ = new std::string("attack-operator-" + std::to_string(getpid()));
    // The mission service reads these as its flags' environment variables; no registration or planner is running,
    // so nothing but the attacks below touches the database.
    setenv("VANTAGE_DATABASE_URL", database_url_->c_str(), 1);
    setenv("VANTAGE_HTTP_LISTEN", ("127.0.0.1:" + std::to_string(http_port_)).c_str(), 1);
    setenv("VANTAGE_OPERATOR_TOKEN", token_->c_str(), 1);
    setenv("VANTAGE_WEB_DIR", "/nonexistent", 1);
    setenv("VANTAGE_REGISTRATION", ("127.0.0.1:" + std::to_string(testing::FreePort())).c_str(), 1);
    setenv("VANTAGE_PLANNER", ("127.0.0.1:" + std::to_string(testing::FreePort())).c_str(), 1);
    setenv("VANTAGE_THERMAL_MODEL", ("127.0.0.1:" + std::to_string(testing::FreePort())).c_str(), 1);
    mission_ = new testing::ServiceProcess(VANTAGE_MISSION_BINARY);
    for (const char* name : {"VANTAGE_DATABASE_URL", "VANTAGE_HTTP_LISTEN", "VANTAGE_OPERATOR_TOKEN", "VANTAGE_WEB_DIR",
                             "VANTAGE_REGISTRATION", "VANTAGE_PLANNER", "VANTAGE_THERMAL_MODEL"}) {
      unsetenv(name);
    }
  }
  static void TearDownTestSuite() {
    delete mission_;
    delete token_;
    delete database_url_;
  }

  void SetUp() override {
    const auto channel = grpc::CreateChannel(mission_->address(), grpc::InsecureChannelCredentials());
    robot_api_ = v1::RobotGateway::NewStub(channel);
    fleet_api_ = v1::Fleet::NewStub(channel);
  }

  grpc::ClientContext* Context(grpc::ClientContext& context) const {
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
    return &context;
  }

  std::string RegisterRobot(const std::string& name) {
    grpc::ClientContext context;
    v1::RegisterRobotRequest request;
    request.set_name(name);
    v1::RegisterRobotResponse response;
    EXPECT_TRUE(robot_api_->RegisterRobot(Context(context), request, &response).ok());
    return response.robot_id();
  }
  v1::Mission CreateMission(const std::string& robot_id, const v1::MissionSettings& settings, grpc::Status* status) {
    grpc::ClientContext context;
    v1::CreateMissionRequest request;
    request.set_robot_id(robot_id);
    request.set_name("attack");
    *request.mutable_settings() = settings;
    v1::Mission mission;
    *status = fleet_api_->CreateMission(Context(context), request, &mission);
    return mission;
  }
  std::string CreateMissionCode(const std::function<void(v1::MissionSettings&)>& edit) {
    v1::MissionSettings settings;
    edit(settings);
    grpc::Status status;
    CreateMission(robot_id_, settings, &status);
    return CodeName(status);
  }

  v1::ScanHeader Header(const std::string& mission_id, std::uint64_t points) const {
    v1::ScanHeader header;
    header.set_scan_id("attack-scan-" + std::to_string(++scan_number_));
    header.set_robot_id(robot_id_);
    header.set_mission_id(mission_id);
    header.set_sequence(1);
    header.set_chunk_count(1);
    header.set_point_count(points);
    header.mutable_odometry_pose()->set_qw(1.0);
    return header;
  }
  static v1::PackedCloud Chunk(int points) {
    PointCloud cloud;
    for (int i = 0; i < points; ++i) cloud.points.emplace_back(1.0 + 0.01 * i, 2.0, 0.5);
    return PackCloud(cloud);
  }
  std::string UploadCode(const v1::ScanHeader& header, const std::vector<v1::PackedCloud>& chunks) {
    grpc::ClientContext context;
    v1::UploadScanResponse response;
    auto writer = robot_api_->UploadScan(Context(context), &response);
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      v1::UploadScanRequest message;
      if (i == 0) *message.mutable_header() = header;
      message.set_chunk_index(static_cast<std::uint32_t>(i));
      *message.mutable_chunk() = chunks[i];
      if (!writer->Write(message)) break;
    }
    writer->WritesDone();
    return CodeName(writer->Finish());
  }
  std::string UploadOne(const std::function<void(v1::ScanHeader&, v1::PackedCloud&)>& edit) {
    v1::ScanHeader header = Header(mission_id_, 10);
    v1::PackedCloud chunk = Chunk(10);
    edit(header, chunk);
    return UploadCode(header, {chunk});
  }
  std::string HeartbeatCode(const std::string& robot_id, double x) {
    grpc::ClientContext context;
    v1::HeartbeatRequest request;
    request.set_robot_id(robot_id);
    request.mutable_odometry_pose()->set_qw(1.0);
    request.mutable_odometry_pose()->set_x(x);
    v1::HeartbeatResponse response;
    return CodeName(robot_api_->Heartbeat(Context(context), request, &response));
  }
  std::string ExportCode(const std::string& mission_id, double voxel_m) {
    grpc::ClientContext context;
    v1::ExportCloudRequest request;
    request.set_mission_id(mission_id);
    request.set_voxel_m(voxel_m);
    auto reader = fleet_api_->ExportCloud(Context(context), request);
    v1::PackedCloud chunk;
    while (reader->Read(&chunk)) {
    }
    return CodeName(reader->Finish());
  }
  std::string MissionCallCode(grpc::Status (v1::Fleet::Stub::*call)(grpc::ClientContext*, const v1::GetMissionRequest&,
                                                                    v1::Mission*),
                              const std::string& mission_id) {
    grpc::ClientContext context;
    v1::GetMissionRequest request;
    request.set_mission_id(mission_id);
    v1::Mission mission;
    return CodeName(((*fleet_api_).*call)(Context(context), request, &mission));
  }
  std::string Http(const std::string& method, const std::string& target, const std::string& token,
                   const std::string& body = "") const {
    return "HTTP " + std::to_string(mission::http::Exchange(http_port_, method, target, token, body).status);
  }
  std::string HttpRaw(const std::string& request) const {
    const int fd = Connect(http_port_);
    if (fd < 0) return "no connection";
    send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    const int status = StatusOfReply(fd);
    close(fd);
    return "HTTP " + std::to_string(status);
  }

  // The data, without pg_dump's per-run \restrict key.
  std::string Dump() const {
    return RunCommand("pg_dump --no-owner --no-privileges --data-only --dbname='" + *database_url_ +
                      "' | grep -v '^\\\\\\(un\\)\\?restrict '");
  }

  static std::string* database_url_;
  static std::string* token_;
  static int http_port_;
  static testing::ServiceProcess* mission_;
  std::unique_ptr<v1::RobotGateway::Stub> robot_api_;
  std::unique_ptr<v1::Fleet::Stub> fleet_api_;
  std::string robot_id_;
  std::string mission_id_;
  std::string aborted_mission_id_;
  mutable int scan_number_ = 0;
};

std::string* AttackTable::database_url_ = nullptr;
std::string* AttackTable::token_ = nullptr;
int AttackTable::http_port_ = 0;
testing::ServiceProcess* AttackTable::mission_ = nullptr;

TEST_F(AttackTable, EveryAttackGetsItsDocumentedErrorAndLeavesTheDatabaseUnchanged) {
  robot_id_ = RegisterRobot("attack-robot");
  grpc::Status status;
  mission_id_ = CreateMission(robot_id_, {}, &status).mission_id();
  ASSERT_TRUE(status.ok()) << status.error_message();
  aborted_mission_id_ = CreateMission(robot_id_, {}, &status).mission_id();
  ASSERT_TRUE(status.ok());
  ASSERT_EQ(MissionCallCode(&v1::Fleet::Stub::AbortMission, aborted_mission_id_), "OK");
  const std::string token = *token_;
  const std::string missions = "/v1/missions/" + mission_id_;

  const std::vector<Attack> attacks = {
      // Mission settings out of range (a NaN or a 0.001° step used to reach the agent and crash-loop it).
      {"CreateMission: NaN horizontal step", "INVALID_ARGUMENT",
       [&] { return CreateMissionCode([](v1::MissionSettings& s) { s.set_horizontal_step_deg(kNaN); }); }},
      {"CreateMission: 0.001 deg step (a sweep of 2e10 rays)", "INVALID_ARGUMENT",
       [&] {
         return CreateMissionCode([](v1::MissionSettings& s) {
           s.set_horizontal_step_deg(0.001);
           s.set_vertical_step_deg(0.001);
         });
       }},
      {"CreateMission: infinite scanner height", "INVALID_ARGUMENT",
       [&] { return CreateMissionCode([](v1::MissionSettings& s) { s.set_scanner_height_m(kInf); }); }},
      {"CreateMission: negative map resolution", "INVALID_ARGUMENT",
       [&] { return CreateMissionCode([](v1::MissionSettings& s) { s.mutable_planner()->set_resolution_m(-0.4); }); }},
      {"CreateMission: 1 mm map resolution", "INVALID_ARGUMENT",
       [&] { return CreateMissionCode([](v1::MissionSettings& s) { s.mutable_planner()->set_resolution_m(0.001); }); }},
      {"CreateMission: field of view upside down", "INVALID_ARGUMENT",
       [&] {
         return CreateMissionCode([](v1::MissionSettings& s) {
           s.mutable_planner()->set_fov_min_deg(80);
           s.mutable_planner()->set_fov_max_deg(-80);
         });
       }},
      {"CreateMission: 4 billion scans", "INVALID_ARGUMENT",
       [&] {
         return CreateMissionCode([](v1::MissionSettings& s) { s.mutable_planner()->set_max_scans(4000000000u); });
       }},
      {"CreateMission: unknown strategy enum value", "INVALID_ARGUMENT",
       [&] {
         return CreateMissionCode(
             [](v1::MissionSettings& s) { s.set_planner_strategy(static_cast<v1::PlannerStrategy>(99)); });
       }},
      {"CreateMission: unknown robot", "NOT_FOUND",
       [&] {
         grpc::Status refused;
         CreateMission("no-such-robot", {}, &refused);
         return CodeName(refused);
       }},
      // Unknown ids and wrong state transitions.
      {"GetMission: unknown id", "NOT_FOUND",
       [&] { return MissionCallCode(&v1::Fleet::Stub::GetMission, "00000000-0000-0000-0000-000000000000"); }},
      {"GetMission: id that is not a UUID", "NOT_FOUND",
       [&] { return MissionCallCode(&v1::Fleet::Stub::GetMission, "'; DROP TABLE missions; --"); }},
      {"AbortMission: unknown id", "NOT_FOUND",
       [&] { return MissionCallCode(&v1::Fleet::Stub::AbortMission, "00000000-0000-0000-0000-000000000000"); }},
      {"AbortMission: a mission already aborted (a no-op)", "OK",
       [&] { return MissionCallCode(&v1::Fleet::Stub::AbortMission, aborted_mission_id_); }},
      {"ExportCloud: unknown mission", "NOT_FOUND", [&] { return ExportCode("no-such-mission", 0.0); }},
      {"ExportCloud: voxel_m NaN", "INVALID_ARGUMENT", [&] { return ExportCode(mission_id_, kNaN); }},
      {"ExportCloud: voxel_m 1e-300 (every point its own voxel, keys overflow)", "INVALID_ARGUMENT",
       [&] { return ExportCode(mission_id_, 1e-300); }},
      {"ExportCloud: voxel_m 1e9", "INVALID_ARGUMENT", [&] { return ExportCode(mission_id_, 1e9); }},
      // Uploads.
      {"UploadScan: declares 2^40 points", "INVALID_ARGUMENT",
       [&] { return UploadOne([](v1::ScanHeader& h, v1::PackedCloud&) { h.set_point_count(1ull << 40); }); }},
      {"UploadScan: declares more points than one scan may hold", "INVALID_ARGUMENT",
       [&] { return UploadOne([](v1::ScanHeader& h, v1::PackedCloud&) { h.set_point_count(kMaxScanPoints + 1); }); }},
      {"UploadScan: 1e308 quantum", "INVALID_ARGUMENT",
       [&] { return UploadOne([](v1::ScanHeader&, v1::PackedCloud& c) { c.set_quantum_m(1e308); }); }},
      {"UploadScan: NaN quantum", "INVALID_ARGUMENT",
       [&] { return UploadOne([](v1::ScanHeader&, v1::PackedCloud& c) { c.set_quantum_m(kNaN); }); }},
      {"UploadScan: chunk claims more points than it carries", "INVALID_ARGUMENT",
       [&] { return UploadOne([](v1::ScanHeader&, v1::PackedCloud& c) { c.set_point_count(1u << 20); }); }},
      {"UploadScan: corrupted chunk (CRC mismatch)", "INVALID_ARGUMENT",
       [&] { return UploadOne([](v1::ScanHeader&, v1::PackedCloud& c) { c.set_crc32(c.crc32() ^ 1u); }); }},
      {"UploadScan: zstd skippable-frame bomb (1 point, 60 MB frame)", "INVALID_ARGUMENT",
       [&] {
         return UploadOne([](v1::ScanHeader& h, v1::PackedCloud& c) {
           h.set_point_count(1);
           std::string skippable(8, '\0');
           const std::uint32_t magic = 0x184D2A50u, size = 60u << 20;
           std::memcpy(skippable.data(), &magic, 4);
           std::memcpy(skippable.data() + 4, &size, 4);
           skippable.resize(8 + size, 'x');
           *c.mutable_data() = Chunk(1).data() + skippable;
           c.set_point_count(1);
           c.set_crc32(Crc32(c.data()));
         });
       }},
      {"UploadScan: NaN odometry pose", "INVALID_ARGUMENT",
       [&] { return UploadOne([](v1::ScanHeader& h, v1::PackedCloud&) { h.mutable_odometry_pose()->set_x(kNaN); }); }},
      {"UploadScan: quaternion of norm 0.5", "INVALID_ARGUMENT",
       [&] { return UploadOne([](v1::ScanHeader& h, v1::PackedCloud&) { h.mutable_odometry_pose()->set_qw(0.5); }); }},
      {"UploadScan: unknown mission", "NOT_FOUND",
       [&] { return UploadOne([](v1::ScanHeader& h, v1::PackedCloud&) { h.set_mission_id("no-such-mission"); }); }},
      {"UploadScan: to an aborted mission", "FAILED_PRECONDITION",
       [&] { return UploadOne([&](v1::ScanHeader& h, v1::PackedCloud&) { h.set_mission_id(aborted_mission_id_); }); }},
      {"UploadScan: no header", "INVALID_ARGUMENT",
       [&] {
         grpc::ClientContext context;
         v1::UploadScanResponse response;
         auto writer = robot_api_->UploadScan(Context(context), &response);
         v1::UploadScanRequest message;
         *message.mutable_chunk() = Chunk(10);
         writer->Write(message);
         writer->WritesDone();
         return CodeName(writer->Finish());
       }},
      {"Heartbeat: NaN pose", "INVALID_ARGUMENT", [&] { return HeartbeatCode(robot_id_, kNaN); }},
      {"Heartbeat: unknown robot", "NOT_FOUND", [&] { return HeartbeatCode("no-such-robot", 0.0); }},
      // REST.
      {"REST: no token", "HTTP 401", [&] { return Http("GET", "/v1/missions", ""); }},
      {"REST: wrong token", "HTTP 401", [&] { return Http("GET", "/v1/missions", token + "x"); }},
      {"REST: unknown mission", "HTTP 404", [&] { return Http("GET", "/v1/missions/no-such-mission", token); }},
      {"REST: abort unknown mission", "HTTP 404", [&] { return Http("POST", "/v1/missions/no-such/abort", token); }},
      {"REST: abort an aborted mission (a no-op)", "HTTP 200",
       [&] { return Http("POST", "/v1/missions/" + aborted_mission_id_ + "/abort", token); }},
      {"REST: CreateMission body not JSON", "HTTP 400", [&] { return Http("POST", "/v1/missions", token, "{robot"); }},
      {"REST: CreateMission 1e999 step", "HTTP 400",
       [&] {
         return Http("POST", "/v1/missions", token,
                     "{\"robot_id\": \"" + robot_id_ + "\", \"settings\": {\"horizontal_step_deg\": 1e999}}");
       }},
      {"REST: CreateMission unknown field", "HTTP 400",
       [&] {
         return Http("POST", "/v1/missions", token, "{\"robot_id\": \"" + robot_id_ + "\", \"settings\": {\"x\": 1}}");
       }},
      {"REST: body over 1 MiB", "HTTP 413",
       [&] { return Http("POST", "/v1/missions", token, "{\"name\": \"" + std::string(2 << 20, 'a') + "\"}"); }},
      {"REST: map voxel_m 0", "HTTP 400", [&] { return Http("GET", missions + "/map?voxel_m=0", token); }},
      {"REST: map voxel_m not a number", "HTTP 400", [&] { return Http("GET", missions + "/map?voxel_m=nan", token); }},
      {"REST: events after a negative id", "HTTP 400",
       [&] { return Http("GET", missions + "/events?after=-5", token); }},
      {"REST: orthoimage path traversal", "HTTP 404",
       [&] { return Http("GET", missions + "/orthoimages/..%2f..%2fetc%2fpasswd", token); }},
      {"REST: static path traversal", "HTTP 404", [&] { return Http("GET", "/../../etc/passwd", ""); }},
      {"REST: unknown method", "HTTP 405", [&] { return Http("DELETE", "/index.html", ""); }},
      {"REST: malformed request line", "HTTP 400", [&] { return HttpRaw("GARBAGE\r\n\r\n"); }},
      {"REST: a 64 KiB header", "HTTP 431",
       [&] { return HttpRaw("GET /v1/missions HTTP/1.1\r\nX-Junk: " + std::string(64 << 10, 'a') + "\r\n\r\n"); }},
      {"REST: 64 slow sockets (slowloris), then the API still answers", "HTTP 200",
       [&] {
         std::vector<int> slow;
         for (int i = 0; i < 64; ++i) {
           const int fd = Connect(http_port_);
           if (fd >= 0) {
             send(fd, "GET /v1/missions HTTP/1.1\r\nHost: x\r\n", 36, MSG_NOSIGNAL);  // and never the end
             slow.push_back(fd);
           }
         }
         const std::string answer = Http("GET", "/v1/missions", token);
         for (const int fd : slow) close(fd);
         return answer;
       }},
      {"REST: 1,000 event-stream clients, then the API still answers", "HTTP 200",
       [&] {
         std::vector<int> streams;
         int refused = 0;
         const std::string request =
             "GET " + missions + "/events HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer " + token + "\r\n\r\n";
         for (int i = 0; i < 1000; ++i) {
           const int fd = Connect(http_port_);
           if (fd < 0) {
             ++refused;
             continue;
           }
           send(fd, request.data(), request.size(), MSG_NOSIGNAL);
           const int status = StatusOfReply(fd);
           if (status == 200) {
             streams.push_back(fd);
           } else {
             ++refused;
             close(fd);
           }
         }
         const std::string answer = Http("GET", "/v1/missions", token);
         for (const int fd : streams) close(fd);
         // Every client got an answer: a stream, or a refusal at once; none hung.
         EXPECT_EQ(streams.size() + static_cast<std::size_t>(refused), 1000u);
         EXPECT_LE(streams.size(), 64u);
         return answer;
       }},
  };

  // The robot and the two missions are in; the state the attacks must leave as it is.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::string before = Dump();
  ASSERT_NE(before.find("attack-robot"), std::string::npos) << "the dump does not hold the set-up";
  std::printf("\n| # | attack | expected | got | database |\n|---|---|---|---|---|\n");
  int row = 0;
  for (const Attack& attack : attacks) {
    const std::string got = attack.run();
    const bool unchanged = Dump() == before;
    std::printf("| %d | %s | %s | %s | %s |\n", ++row, attack.name.c_str(), attack.expected.c_str(), got.c_str(),
                unchanged ? "unchanged" : "CHANGED");
    EXPECT_EQ(got, attack.expected) << attack.name;
    EXPECT_TRUE(unchanged) << attack.name << " changed the database";
  }
  std::fflush(stdout);
  EXPECT_GE(attacks.size(), 40u);
}

}  // namespace
}  // namespace vantage
