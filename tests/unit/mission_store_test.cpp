#include <gtest/gtest.h>

#include <thread>

#include <nlohmann/json.hpp>

#include "mission/lib/state_machine.hpp"
#include "mission/store/migrations.hpp"
#include "mission/store/store.hpp"
#include "support/database/store_fixture.hpp"
#include "vantage/wire/codec.hpp"

namespace vantage::mission {
namespace {

// Not migrated by the fixture: some tests are about migrating.
class MissionStoreTest : public testing::StoreFixture {
 protected:
  MissionStoreTest() : StoreFixture(/*migrate=*/false) {}

  long Count(const std::string& sql) {
    pqxx::connection connection(url_);
    pqxx::work tx(connection);
    return tx.exec1(sql)[0].as<long>();
  }

  // A robot and a mission in the created state, ready for scan 1.
  v1::Mission NewMission() {
    store_->Migrate();
    const v1::Robot robot = store_->RegisterRobot("robot-" + std::to_string(++robots_));
    v1::MissionSettings settings;
    settings.set_scanner_height_m(1.4);
    return store_->CreateMission(robot.robot_id(), "lab", settings);
  }

  static v1::ScanHeader Header(const v1::Mission& mission, const std::string& scan_id, std::uint32_t sequence,
                               std::uint32_t chunk_count, std::uint64_t point_count) {
    v1::ScanHeader header;
    header.set_scan_id(scan_id);
    header.set_robot_id(mission.robot_id());
    header.set_mission_id(mission.mission_id());
    header.set_sequence(sequence);
    header.set_chunk_count(chunk_count);
    header.set_point_count(point_count);
    header.mutable_odometry_pose()->set_x(1.5);
    header.mutable_odometry_pose()->set_qw(1.0);
    header.mutable_true_pose()->set_y(-2.25);
    header.mutable_scanner()->set_max_range_m(70.0);
    return header;
  }

  // Three chunks of 10 points each, with distinct coordinates so the round trip can be checked exactly.
  static std::map<std::uint32_t, v1::PackedCloud> Chunks() {
    std::map<std::uint32_t, v1::PackedCloud> chunks;
    for (std::uint32_t c = 0; c < 3; ++c) {
      PointCloud cloud;
      for (int i = 0; i < 10; ++i) cloud.points.emplace_back(c, i * 0.5, 1.25);
      chunks[c] = PackCloud(cloud);
    }
    return chunks;
  }

  int robots_ = 0;
};

TEST_F(MissionStoreTest, MigrationsRunOnceEvenWhenReplicasStartTogether) {
  std::atomic<int> applied{0};
  std::vector<std::thread> replicas;
  for (int i = 0; i < 3; ++i) {
    replicas.emplace_back([&] {
      ConnectionPool pool({.database_url = url_});
      Store replica(pool);
      applied += replica.Migrate();
    });
  }
  for (std::thread& replica : replicas) replica.join();
  const int migrations = static_cast<int>(Migrations().size());
  EXPECT_EQ(applied.load(), migrations) << "each migration applied once among all replicas";
  EXPECT_EQ(store_->Migrate(), 0);
  EXPECT_EQ(Count("SELECT count(*) FROM schema_migrations"), migrations);
  EXPECT_EQ(Count("SELECT count(*) FROM information_schema.tables WHERE table_name IN ('robots', 'missions', "
                  "'scans', 'scan_chunks', 'registrations', 'plans', 'events')"),
            7);
}

TEST_F(MissionStoreTest, RegisteringARobotTwiceGivesTheSameId) {
  store_->Migrate();
  const v1::Robot first = store_->RegisterRobot("volta-1");
  const v1::Robot again = store_->RegisterRobot("volta-1");
  const v1::Robot other = store_->RegisterRobot("volta-2");
  EXPECT_EQ(first.robot_id(), again.robot_id());
  EXPECT_NE(first.robot_id(), other.robot_id());
  EXPECT_TRUE(IsUuid(first.robot_id()));
  EXPECT_EQ(store_->ListRobots().size(), 2u);
  EXPECT_FALSE(store_->GetRobot("not-a-uuid").has_value());
}

TEST_F(MissionStoreTest, AScanBecomesCompleteOnlyWithAllChunksAndResendingIsIdempotent) {
  const v1::Mission mission = NewMission();
  const v1::ScanHeader header = Header(mission, "scan-a", 1, 3, 30);
  std::map<std::uint32_t, v1::PackedCloud> all = Chunks();

  const StoreScanResult first = store_->StoreScan(header, {{0, all[0]}, {1, all[1]}});
  EXPECT_EQ(first.chunks_stored, 2u);
  EXPECT_FALSE(first.complete);
  EXPECT_FALSE(store_->NextUnregisteredScan(mission.mission_id()).has_value()) << "an incomplete scan is not work";
  EXPECT_EQ(store_->GetMission(mission.mission_id())->scans_stored(), 0u);

  const StoreScanResult resent = store_->StoreScan(header, {{0, all[0]}, {1, all[1]}});
  EXPECT_EQ(resent.chunks_stored, 2u);
  EXPECT_FALSE(resent.complete);
  EXPECT_EQ(Count("SELECT count(*) FROM scan_chunks WHERE scan_id = 'scan-a'"), 2);

  const StoreScanResult last = store_->StoreScan(header, {{1, all[1]}, {2, all[2]}});
  EXPECT_EQ(last.chunks_stored, 3u);
  EXPECT_TRUE(last.complete);
  EXPECT_TRUE(last.newly_complete);
  const StoreScanResult again = store_->StoreScan(header, all);
  EXPECT_TRUE(again.complete);
  EXPECT_FALSE(again.newly_complete);
  EXPECT_EQ(Count("SELECT count(*) FROM scan_chunks WHERE scan_id = 'scan-a'"), 3);
  EXPECT_EQ(Count("SELECT count(*) FROM events WHERE type = 'scan.stored'"), 1);

  const v1::Mission after = *store_->GetMission(mission.mission_id());
  EXPECT_EQ(after.state(), v1::MISSION_STATE_SCANNING);
  EXPECT_EQ(after.scans_stored(), 1u);
  const std::optional<v1::ScanHeader> work = store_->NextUnregisteredScan(mission.mission_id());
  ASSERT_TRUE(work.has_value());
  EXPECT_EQ(work->scan_id(), "scan-a");
  EXPECT_DOUBLE_EQ(work->odometry_pose().x(), 1.5);
  EXPECT_DOUBLE_EQ(work->true_pose().y(), -2.25);
  EXPECT_DOUBLE_EQ(work->scanner().max_range_m(), 70.0);
  EXPECT_EQ(store_->ExpectedSequence(mission.mission_id()), 2u);

  const std::vector<v1::PackedCloud> loaded = store_->LoadChunks("scan-a");
  ASSERT_EQ(loaded.size(), 3u);
  for (std::uint32_t c = 0; c < 3; ++c) {
    const PointCloud cloud = UnpackCloud(loaded[c]);
    ASSERT_EQ(cloud.size(), 10u);
    EXPECT_NEAR(cloud.points[7].x(), c, 1e-9);
    EXPECT_NEAR(cloud.points[7].y(), 3.5, 1e-9);
  }
}

TEST_F(MissionStoreTest, WrongSequenceAndInconsistentPointCountsStoreNothing) {
  const v1::Mission mission = NewMission();
  EXPECT_THROW(store_->StoreScan(Header(mission, "scan-b", 2, 3, 30), Chunks()), store::Conflict);
  EXPECT_THROW(store_->StoreScan(Header(mission, "scan-c", 1, 3, 31), Chunks()), store::Invalid);
  EXPECT_EQ(Count("SELECT count(*) FROM scans"), 0);
  EXPECT_EQ(Count("SELECT count(*) FROM scan_chunks"), 0);
  EXPECT_EQ(store_->GetMission(mission.mission_id())->state(), v1::MISSION_STATE_CREATED);
}

TEST_F(MissionStoreTest, TransitionsFollowTheStateMachineAndRecordEvents) {
  const v1::Mission mission = NewMission();
  EXPECT_THROW(store_->TransitionMission(mission.mission_id(), v1::MISSION_STATE_PLANNING, "skip"), TransitionError);
  EXPECT_EQ(store_->GetMission(mission.mission_id())->state(), v1::MISSION_STATE_CREATED);
  store_->TransitionMission(mission.mission_id(), v1::MISSION_STATE_SCANNING, "go");
  const v1::Mission aborted = store_->TransitionMission(mission.mission_id(), v1::MISSION_STATE_ABORTED, "operator");
  EXPECT_EQ(aborted.state(), v1::MISSION_STATE_ABORTED);
  EXPECT_EQ(aborted.stop_reason(), "operator");
  EXPECT_THROW(store_->TransitionMission(mission.mission_id(), v1::MISSION_STATE_SCANNING, "again"), TransitionError);

  const std::vector<v1::MissionEvent> events = store_->ListEvents(mission.mission_id(), 0);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].type(), "mission.created");
  EXPECT_EQ(events[1].type(), "state.changed");
  EXPECT_EQ(events[1].state(), v1::MISSION_STATE_SCANNING);
  EXPECT_EQ(events[2].type(), "state.changed");
  EXPECT_EQ(events[3].type(), "mission.aborted");
  EXPECT_EQ(events[3].state(), v1::MISSION_STATE_ABORTED);
  EXPECT_EQ(store_->ListEvents(mission.mission_id(), events[1].event_id()).size(), 2u);
  EXPECT_TRUE(store_->ActiveMissionIds().empty());
}

TEST_F(MissionStoreTest, RegistrationsAndPlansAreStoredOnce) {
  const v1::Mission mission = NewMission();
  store_->StoreScan(Header(mission, "scan-a", 1, 3, 30), Chunks());
  v1::Pose pose;
  pose.set_x(0.125);
  pose.set_qw(1.0);
  v1::RegistrationQuality quality;
  quality.set_passed(true);
  quality.set_fitness(0.97);
  EXPECT_TRUE(store_->SaveRegistration(mission.mission_id(), "scan-a", pose, quality));
  quality.set_fitness(0.5);
  EXPECT_FALSE(store_->SaveRegistration(mission.mission_id(), "scan-a", pose, quality));

  const std::vector<RegisteredScan> registered = store_->RegisteredScans(mission.mission_id());
  ASSERT_EQ(registered.size(), 1u);
  EXPECT_DOUBLE_EQ(registered[0].estimated_pose.x(), 0.125);
  const std::vector<v1::ScanRecord> scans = store_->ListScans(mission.mission_id());
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_TRUE(scans[0].registered());
  EXPECT_DOUBLE_EQ(scans[0].quality().fitness(), 0.97);

  v1::Plan plan;
  plan.set_after_scan(1);
  plan.set_phase(v1::PHASE_STRUCTURAL);
  plan.mutable_next_pose()->set_x(3.0);
  plan.add_path()->set_x(1.0);
  plan.add_path()->set_x(3.0);
  EXPECT_TRUE(store_->SavePlan(mission.mission_id(), plan, "nbv"));
  EXPECT_FALSE(store_->SavePlan(mission.mission_id(), plan, "nbv"));
  const std::optional<StoredPlan> stored = store_->FindPlan(mission.mission_id(), 1, v1::PHASE_STRUCTURAL);
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(stored->plan.path_size(), 2);
  EXPECT_DOUBLE_EQ(stored->plan.next_pose().x(), 3.0);
  EXPECT_EQ(store_->ListPlans(mission.mission_id()).size(), 1u);
}

TEST_F(MissionStoreTest, EventPayloadsCarryTypedValues) {
  const v1::Mission mission = NewMission();
  // A reason may quote anything (a robot's input, a service's message): it must come back as it went in.
  const std::string reason = "operator said \"stop\"\n\tnow \\ \x01";
  store_->StoreScan(Header(mission, "scan-a", 1, 3, 30), Chunks());
  store_->TransitionMission(mission.mission_id(), v1::MISSION_STATE_ABORTED, reason);
  const std::vector<v1::MissionEvent> events = store_->ListEvents(mission.mission_id(), 0);
  ASSERT_EQ(events.size(), 5u);  // created, → scanning, scan.stored, → aborted, mission.aborted
  const nlohmann::json created = nlohmann::json::parse(events[0].json());
  EXPECT_EQ(created["robot_id"], mission.robot_id());
  EXPECT_EQ(created["name"], "lab");
  EXPECT_DOUBLE_EQ(created["settings"]["scanner_height_m"].get<double>(), 1.4);
  const nlohmann::json stored = nlohmann::json::parse(events[2].json());
  EXPECT_EQ(events[2].type(), "scan.stored");
  EXPECT_EQ(stored, nlohmann::json({{"scan_id", "scan-a"}, {"sequence", 1}, {"point_count", 30}, {"chunk_count", 3}}));
  const nlohmann::json changed = nlohmann::json::parse(events[3].json());
  EXPECT_EQ(changed,
            nlohmann::json({{"from", "scanning"}, {"to", "aborted"}, {"phase", "structural"}, {"reason", reason}}));
  EXPECT_EQ(nlohmann::json::parse(events[4].json()), nlohmann::json({{"reason", reason}}));
}

TEST(MissionStoreErrors, AnUnreachableDatabaseIsUnavailableNotAPqxxError) {
  // Nothing listens on port 1: every connection attempt is refused at once.
  ConnectionPool pool({.database_url = "postgresql://127.0.0.1:1/none?connect_timeout=2", .reconnect_attempts = 2});
  Store store(pool);
  EXPECT_THROW(store.ListRobots(), store::Unavailable);
  EXPECT_THROW(store.GetMission("00000000-0000-0000-0000-000000000001"), store::Unavailable);
  EXPECT_THROW(store.TryLeaseMission("00000000-0000-0000-0000-000000000001"), store::Unavailable);
}

TEST_F(MissionStoreTest, OnlyOneWorkerLeasesAMission) {
  const v1::Mission mission = NewMission();
  std::unique_ptr<MissionLease> lease = store_->TryLeaseMission(mission.mission_id());
  ASSERT_NE(lease, nullptr);
  EXPECT_EQ(store_->TryLeaseMission(mission.mission_id()), nullptr);
  lease.reset();
  EXPECT_NE(store_->TryLeaseMission(mission.mission_id()), nullptr);
}

}  // namespace
}  // namespace vantage::mission
