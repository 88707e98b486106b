// The REST gateway end to end: the real HTTP server (Boost.Beast) on a loopback port, over a real PostgreSQL with
// stored scans, asked by a plain socket client. Checks status codes, JSON bodies, the map's points against the
// scans' known poses, the event stream and auth.
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "mission/http/http_stack.hpp"
#include "support/database/store_fixture.hpp"
#include "support/http_exchange.hpp"
#include "support/mission_callers.hpp"
#include "vantage/wire/codec.hpp"

namespace vantage::mission::http {
namespace {

float FloatAt(const std::string& bytes, std::size_t offset) {
  float value = 0;
  std::memcpy(&value, bytes.data() + offset, 4);
  return value;
}
std::uint32_t UintAt(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + offset, 4);
  return value;
}

constexpr char kToken[] = "operator-test-token";

class MissionRestTest : public testing::StoreFixture {
 protected:
  void SetUp() override {
    StoreFixture::SetUp();
    fleet_ = std::make_unique<FleetOperations>(*store_, notifier_);
    callers_ = std::make_unique<testing::MissionCallers>(*store_);
    robot_ = store_->RegisterRobot("rest-robot");
    mission_ = store_->CreateMission(robot_.robot_id(), "rest mission", {});
    callers_->startup.Add({.role = auth::Role::kOperator, .robot_id = "", .token_id = "op"}, auth::DigestOf(kToken));
    HttpStackSettings settings;
    settings.server.listen_address = "127.0.0.1:0";
    settings.web_dir = "/nonexistent";
    settings.events.poll_interval = std::chrono::milliseconds(50);
    http_ =
        std::make_unique<HttpStack>(settings, callers_->authenticator, *store_, notifier_, *fleet_, callers_->admin);
    port_ = http_->Start();
  }
  void TearDown() override { http_->Stop(); }

  // A 1 m × 1 m floor patch, 11 × 11 points at voxel centres (so no point sits on a 5 cm voxel boundary), stored
  // and registered at x offset `x_m` in the mission frame.
  void StoreRegisteredScan(const std::string& scan_id, std::uint32_t sequence, double x_m) {
    PointCloud cloud;
    for (int i = 0; i <= 10; ++i) {
      for (int j = 0; j <= 10; ++j) {
        cloud.points.emplace_back(0.025 + 0.1 * i, 0.025 + 0.1 * j, 0.025);
        cloud.intensities.push_back(0.25f * static_cast<float>(sequence));  // in [0, 1], as the codec keeps it
      }
    }
    v1::ScanHeader header;
    header.set_scan_id(scan_id);
    header.set_robot_id(robot_.robot_id());
    header.set_mission_id(mission_.mission_id());
    header.set_sequence(sequence);
    header.set_chunk_count(1);
    header.set_point_count(cloud.size());
    header.mutable_odometry_pose()->set_qw(1.0);
    store_->StoreScan(header, {{0, PackCloud(cloud)}});
    v1::Pose pose;
    pose.set_x(x_m);
    pose.set_qw(1.0);
    v1::RegistrationQuality quality;
    quality.set_passed(true);
    quality.set_fitness(0.9);
    ASSERT_TRUE(store_->SaveRegistration(mission_.mission_id(), scan_id, pose, quality));
  }

  std::string MissionPath(const std::string& rest = "") const { return "/v1/missions/" + mission_.mission_id() + rest; }

  ChangeNotifier notifier_;
  std::unique_ptr<FleetOperations> fleet_;
  std::unique_ptr<testing::MissionCallers> callers_;
  v1::Robot robot_;
  v1::Mission mission_;
  std::unique_ptr<HttpStack> http_;
  int port_ = 0;
};

TEST_F(MissionRestTest, HealthIsAnonymousEverythingElseNeedsTheToken) {
  const Reply health = Exchange(port_, "GET", "/healthz");
  EXPECT_EQ(health.status, 200);
  EXPECT_EQ(health.body, R"({"status":"SERVING"})");
  for (const std::string& path : {std::string("/v1/robots"), std::string("/v1/missions"), MissionPath("/map")}) {
    const Reply anonymous = Exchange(port_, "GET", path);
    EXPECT_EQ(anonymous.status, 401) << path;
    EXPECT_NE(anonymous.body.find(R"("code":"UNAUTHENTICATED")"), std::string::npos) << anonymous.body;
    EXPECT_NE(anonymous.head.find("WWW-Authenticate: Bearer"), std::string::npos);
    EXPECT_EQ(Exchange(port_, "GET", path, "not-the-token").status, 401) << path;
  }
  const Reply robots = Exchange(port_, "GET", "/v1/robots", kToken);
  EXPECT_EQ(robots.status, 200);
  EXPECT_NE(robots.body.find(R"("name":"rest-robot")"), std::string::npos) << robots.body;
  EXPECT_NE(robots.head.find("Content-Type: application/json"), std::string::npos);
}

TEST_F(MissionRestTest, MissionsAndErrors) {
  const Reply mission = Exchange(port_, "GET", MissionPath(), kToken);
  EXPECT_EQ(mission.status, 200);
  EXPECT_NE(mission.body.find(R"("mission_id":")" + mission_.mission_id()), std::string::npos);
  EXPECT_NE(mission.body.find(R"("state":"MISSION_STATE_CREATED")"), std::string::npos);
  EXPECT_NE(mission.body.find(R"("scans_stored":0)"), std::string::npos) << "zeros are printed";
  const Reply list = Exchange(port_, "GET", "/v1/missions?robot_id=" + robot_.robot_id(), kToken);
  EXPECT_NE(list.body.find(mission_.mission_id()), std::string::npos);

  const Reply unknown = Exchange(port_, "GET", "/v1/missions/00000000-0000-0000-0000-000000000000", kToken);
  EXPECT_EQ(unknown.status, 404);
  EXPECT_NE(unknown.body.find(R"("code":"NOT_FOUND")"), std::string::npos);
  EXPECT_EQ(Exchange(port_, "GET", "/v1/missions/not-a-uuid/scans", kToken).status, 404);
  EXPECT_EQ(Exchange(port_, "GET", "/v1/nothing", kToken).status, 404);
  EXPECT_EQ(Exchange(port_, "DELETE", MissionPath(), kToken).status, 405);
}

TEST_F(MissionRestTest, CreateMissionValidatesItsJsonBody) {
  const Reply malformed = Exchange(port_, "POST", "/v1/missions", kToken, R"({"robot_id": )");
  EXPECT_EQ(malformed.status, 400);
  EXPECT_NE(malformed.body.find(R"({"error":{"code":"INVALID_ARGUMENT","message":")"), std::string::npos)
      << malformed.body;
  const Reply misspelt =
      Exchange(port_, "POST", "/v1/missions", kToken, R"({"robot_id":")" + robot_.robot_id() + R"(","nmae":"x"})");
  EXPECT_EQ(misspelt.status, 400);
  const Reply wrong_strategy =
      Exchange(port_, "POST", "/v1/missions", kToken,
               R"({"robot_id":")" + robot_.robot_id() + R"(","settings":{"planner_strategy":"greedy"}})");
  EXPECT_EQ(wrong_strategy.status, 400);
  EXPECT_NE(wrong_strategy.body.find("unknown planner_strategy"), std::string::npos);
  EXPECT_EQ(
      Exchange(port_, "POST", "/v1/missions", kToken, R"({"robot_id":"00000000-0000-0000-0000-000000000000"})").status,
      404);
  EXPECT_EQ(store_->ListMissions("").size(), 1u) << "no failed request created anything";

  const Reply created =
      Exchange(port_, "POST", "/v1/missions", kToken, R"({"robot_id":")" + robot_.robot_id() + R"(","name":"second"})");
  EXPECT_EQ(created.status, 201) << created.body;
  EXPECT_NE(created.body.find(R"("name":"second")"), std::string::npos);
  EXPECT_EQ(store_->ListMissions("").size(), 2u);
}

TEST_F(MissionRestTest, MapIsTheCombinedCloudAtTheScansPoses) {
  StoreRegisteredScan("scan-1", 1, 0.0);
  StoreRegisteredScan("scan-2", 2, 0.5);  // overlaps the first on x in [0.5, 1.0]: 5 of its 11 columns are new
  const Reply scans = Exchange(port_, "GET", MissionPath("/scans"), kToken);
  EXPECT_EQ(scans.status, 200);
  EXPECT_NE(scans.body.find("scan-2"), std::string::npos);

  const Reply map = Exchange(port_, "GET", MissionPath("/map?max_points=1000&voxel_m=0.05"), kToken);
  ASSERT_EQ(map.status, 200) << map.body;
  EXPECT_NE(map.head.find("Content-Type: application/octet-stream"), std::string::npos);
  ASSERT_GE(map.body.size(), 32u);
  EXPECT_EQ(map.body.substr(0, 4), "VPC1");
  const std::uint32_t count = UintAt(map.body, 4);
  EXPECT_EQ(count, 121u + 55u);
  EXPECT_EQ(UintAt(map.body, 8), 1u);
  EXPECT_EQ(UintAt(map.body, 16), 2u);
  ASSERT_EQ(map.body.size(), 32u + count * 16);
  float max_x = 0;
  int from_second = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    max_x = std::max(max_x, FloatAt(map.body, 32 + 12 * i));
    EXPECT_NEAR(FloatAt(map.body, 32 + 12 * i + 8), 0.025f, 1e-4);
    from_second += std::abs(FloatAt(map.body, 32 + 12 * count + 4 * i) - 0.5f) < 1e-3f;
  }
  EXPECT_NEAR(max_x, 1.525f, 1e-4) << "the second scan is placed at its registered pose";
  EXPECT_EQ(from_second, 55);

  const Reply decimated = Exchange(port_, "GET", MissionPath("/map?max_points=100&voxel_m=0.05"), kToken);
  EXPECT_EQ(UintAt(decimated.body, 4), 100u);
  EXPECT_EQ(UintAt(decimated.body, 12), 176u);
  EXPECT_EQ(Exchange(port_, "GET", MissionPath("/map?max_points=0"), kToken).status, 400);
  EXPECT_EQ(Exchange(port_, "GET", MissionPath("/map?voxel_m=abc"), kToken).status, 400);
  EXPECT_EQ(Exchange(port_, "GET", MissionPath("/map?voxel_m=0.001"), kToken).status, 400);
}

// The planes as planes.json: an empty list before the thermal model answered, then the stored model; the same model
// through the fleet gRPC call.
TEST_F(MissionRestTest, PlanesAreTheStoredModelAsPlanesJson) {
  const Reply empty = Exchange(port_, "GET", MissionPath("/planes"), kToken);
  ASSERT_EQ(empty.status, 200) << empty.body;
  const nlohmann::json before = nlohmann::json::parse(empty.body);
  EXPECT_EQ(before.at("frame"), "mission");
  EXPECT_TRUE(before.at("planes").is_array() && before.at("planes").empty());
  EXPECT_EQ(Exchange(port_, "GET", "/v1/missions/00000000-0000-0000-0000-000000000000/planes", kToken).status, 404);
  EXPECT_EQ(Exchange(port_, "GET", "/v1/missions/not-a-uuid/planes", kToken).status, 404);
  EXPECT_EQ(Exchange(port_, "GET", MissionPath("/planes")).status, 401);

  v1::PlaneModel model;
  model.set_mission_id(mission_.mission_id());
  model.set_frame("mission");
  model.add_scan_ids("scan-1");
  v1::Plane* floor = model.add_planes();
  floor->set_id(3);
  floor->set_label(v1::PLANE_LABEL_FLOOR);
  floor->mutable_normal()->set_z(1.0);
  floor->set_area_m2(12.5);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {5, 0}, {5, 2.5}}) {
    v1::Vector3* vertex = floor->add_vertices();
    vertex->set_x(x);
    vertex->set_y(y);
  }
  store_->SavePlaneModel(model);
  model.mutable_planes(0)->set_area_m2(13.0);
  store_->SavePlaneModel(model);  // the latest replaces the one before

  const Reply stored = Exchange(port_, "GET", MissionPath("/planes"), kToken);
  ASSERT_EQ(stored.status, 200) << stored.body;
  const nlohmann::json after = nlohmann::json::parse(stored.body);
  ASSERT_EQ(after.at("planes").size(), 1u);
  EXPECT_EQ(after.at("planes")[0].at("id"), 3);
  EXPECT_EQ(after.at("planes")[0].at("label"), "floor");
  EXPECT_DOUBLE_EQ(after.at("planes")[0].at("area_m2").get<double>(), 13.0);
  EXPECT_EQ(after.at("planes")[0].at("vertices").size(), 3u);
  EXPECT_EQ(after.at("planes")[0].at("normal").get<std::vector<double>>(), (std::vector<double>{0, 0, 1}));

  grpc::ServerContext context;
  v1::GetMissionRequest request;
  request.set_mission_id(mission_.mission_id());
  v1::PlaneModel fetched;
  ASSERT_TRUE(fleet_->GetPlanes(&context, &request, &fetched).ok());
  ASSERT_EQ(fetched.planes_size(), 1);
  EXPECT_DOUBLE_EQ(fetched.planes(0).area_m2(), 13.0);
  EXPECT_EQ(fetched.scan_ids_size(), 1);
}

TEST_F(MissionRestTest, LatestPlanWithPathAndCandidates) {
  EXPECT_NE(Exchange(port_, "GET", MissionPath("/plans"), kToken).body.find(R"("latest":null)"), std::string::npos);
  for (std::uint32_t after = 1; after <= 2; ++after) {
    v1::Plan plan;
    plan.set_after_scan(after);
    plan.set_phase(v1::PHASE_STRUCTURAL);
    plan.set_unknown_voxels(1000 / after);
    plan.mutable_next_pose()->set_x(2.0 * after);
    plan.add_path()->set_x(1.0);
    plan.add_path()->set_x(2.0 * after);
    auto* candidate = plan.add_top_candidates();
    candidate->set_x(2.0 * after);
    candidate->set_score(7.5);
    ASSERT_TRUE(store_->SavePlan(mission_.mission_id(), plan, "nbv"));
  }
  const Reply plans = Exchange(port_, "GET", MissionPath("/plans"), kToken);
  ASSERT_EQ(plans.status, 200);
  EXPECT_NE(plans.body.find(R"("latest":{"after_scan":2)"), std::string::npos) << plans.body;
  EXPECT_NE(plans.body.find(R"("top_candidates":[{"x":4,"y":0,"gain":0,"score":7.5}])"), std::string::npos);
  EXPECT_NE(plans.body.find(R"("latest_kind":"nbv")"), std::string::npos);
  EXPECT_NE(plans.body.find(R"("unknown_voxels":"1000")"), std::string::npos) << "history has every plan";
  EXPECT_NE(plans.body.find(R"("unknown_voxels":"500")"), std::string::npos);
}

TEST_F(MissionRestTest, EventStreamSendsTheEventsAndEndsWhenTheMissionEnds) {
  const Reply aborted = Exchange(port_, "POST", MissionPath("/abort"), kToken);
  EXPECT_EQ(aborted.status, 200);
  EXPECT_NE(aborted.body.find("MISSION_STATE_ABORTED"), std::string::npos);
  EXPECT_EQ(Exchange(port_, "POST", MissionPath("/abort"), kToken).status, 200) << "aborting again is a no-op";

  const Reply events = Exchange(port_, "GET", MissionPath("/events"), kToken);
  EXPECT_EQ(events.status, 200);
  EXPECT_NE(events.head.find("Content-Type: text/event-stream"), std::string::npos);
  EXPECT_NE(events.head.find("Transfer-Encoding: chunked"), std::string::npos);
  EXPECT_NE(events.body.find("event: mission.created\n"), std::string::npos) << events.body;
  EXPECT_NE(events.body.find("event: mission.aborted\n"), std::string::npos);
  EXPECT_NE(events.body.find("MISSION_STATE_ABORTED"), std::string::npos);
  EXPECT_NE(events.body.find("event: end"), std::string::npos);
  // Resuming after every event sent: nothing but the end.
  const std::size_t last = events.body.rfind("id: ");
  ASSERT_NE(last, std::string::npos);
  const std::string final_id = events.body.substr(last + 4, events.body.find('\n', last) - last - 4);
  const Reply resumed = Exchange(port_, "GET", MissionPath("/events?after=" + final_id), kToken);
  EXPECT_EQ(resumed.body.find("event: mission."), std::string::npos) << resumed.body;
  EXPECT_NE(resumed.body.find("event: end"), std::string::npos);
  EXPECT_EQ(Exchange(port_, "GET", MissionPath("/events?after=x"), kToken).status, 400);
}

TEST_F(MissionRestTest, StopEndsAnOpenEventStream) {
  // A live mission's stream stays open; stopping the server must still return promptly and close it. The client
  // gives up after 5 s, so a stream left open fails the time bound below instead of hanging the test.
  Reply reply;
  std::thread client(
      [&] { reply = Exchange(port_, "GET", MissionPath("/events"), kToken, "", std::chrono::milliseconds(5000)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto stopping = std::chrono::steady_clock::now();
  http_->Stop();
  client.join();
  EXPECT_LT(std::chrono::steady_clock::now() - stopping, std::chrono::milliseconds(2000))
      << "the server stopped and closed the stream";
  EXPECT_EQ(reply.status, 200);
}

TEST_F(MissionRestTest, TokensAreMadeListedAndRevokedByAdminsOnly) {
  const auto count_tokens = [this] {
    pqxx::connection connection(url_);
    pqxx::work tx(connection);
    return tx.exec1("SELECT count(*) FROM tokens")[0].as<long>();
  };
  const std::string body = R"({"role":"robot","robot_name":"rest-robot-2","label":"bench"})";
  EXPECT_EQ(Exchange(port_, "POST", "/v1/tokens", "", body).status, 401);
  const Reply by_operator = Exchange(port_, "POST", "/v1/tokens", kToken, body);
  EXPECT_EQ(by_operator.status, 403);
  EXPECT_NE(by_operator.body.find(R"("code":"PERMISSION_DENIED")"), std::string::npos) << by_operator.body;
  EXPECT_EQ(Exchange(port_, "GET", "/v1/tokens", kToken).status, 403);
  EXPECT_EQ(count_tokens(), 0);
  EXPECT_EQ(store_->ListRobots().size(), 1u) << "a refused robot token registers no robot";

  const std::string admin = callers_->admin_token;
  EXPECT_EQ(Exchange(port_, "POST", "/v1/tokens", admin, R"({"role":"robot","robt_name":"x"})").status, 400);
  EXPECT_EQ(Exchange(port_, "POST", "/v1/tokens", admin, R"({"role":"service"})").status, 400);
  EXPECT_EQ(count_tokens(), 0);
  const Reply created = Exchange(port_, "POST", "/v1/tokens", admin, body);
  ASSERT_EQ(created.status, 201) << created.body;
  const nlohmann::json answer = nlohmann::json::parse(created.body);
  const std::string secret = answer["secret"];
  const std::string token_id = answer["token"]["token_id"];
  EXPECT_EQ(secret.rfind("vtk_", 0), 0u);
  EXPECT_EQ(answer["token"]["role"], "robot");
  EXPECT_EQ(answer["token"]["robot_name"], "rest-robot-2");
  EXPECT_EQ(count_tokens(), 1);
  // A robot token is no key to the REST API.
  EXPECT_EQ(Exchange(port_, "GET", "/v1/robots", secret).status, 403);

  const Reply listed = Exchange(port_, "GET", "/v1/tokens", admin);
  ASSERT_EQ(listed.status, 200);
  EXPECT_EQ(nlohmann::json::parse(listed.body)["tokens"].size(), 1u);
  EXPECT_EQ(listed.body.find(secret), std::string::npos) << "a listing never shows a secret";

  EXPECT_EQ(Exchange(port_, "DELETE", "/v1/tokens/00000000-0000-0000-0000-000000000000", admin).status, 404);
  EXPECT_EQ(Exchange(port_, "DELETE", "/v1/tokens/" + token_id, kToken).status, 403);
  const Reply revoked = Exchange(port_, "DELETE", "/v1/tokens/" + token_id, admin);
  ASSERT_EQ(revoked.status, 200) << revoked.body;
  EXPECT_NE(nlohmann::json::parse(revoked.body)["revoked_at"].get<std::string>(), "");
  EXPECT_FALSE(store_->FindLiveToken(auth::HexOf(auth::DigestOf(secret))).has_value());
}

}  // namespace
}  // namespace vantage::mission::http
