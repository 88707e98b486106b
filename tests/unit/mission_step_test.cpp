#include <gtest/gtest.h>

#include <variant>

#include "mission/lib/mission_step.hpp"

namespace vantage::mission {
namespace {

StoredMissionState InState(v1::MissionState state) {
  StoredMissionState stored;
  stored.mission.set_mission_id("m");
  stored.mission.set_state(state);
  stored.mission.set_phase(v1::PHASE_STRUCTURAL);
  return stored;
}

v1::ScanHeader Header(const std::string& scan_id, std::uint32_t sequence) {
  v1::ScanHeader header;
  header.set_scan_id(scan_id);
  header.set_sequence(sequence);
  return header;
}

LastRegistration Registered(const std::string& scan_id, std::uint32_t sequence, bool passed) {
  LastRegistration last;
  last.header = Header(scan_id, sequence);
  last.passed = passed;
  return last;
}

StoredPlan PlanOfKind(const std::string& kind, bool stop, const std::string& stop_reason = "") {
  StoredPlan stored;
  stored.kind = kind;
  stored.plan.set_stop(stop);
  stored.plan.set_stop_reason(stop_reason);
  return stored;
}

step::Transition TransitionOf(const Step& next) {
  EXPECT_TRUE(std::holds_alternative<step::Transition>(next));
  return std::holds_alternative<step::Transition>(next) ? std::get<step::Transition>(next) : step::Transition{};
}

TEST(MissionStep, EndedAndPausedMissionsWait) {
  for (const v1::MissionState state :
       {v1::MISSION_STATE_COMPLETED, v1::MISSION_STATE_ABORTED, v1::MISSION_STATE_FAILED, v1::MISSION_STATE_PAUSED}) {
    StoredMissionState stored = InState(state);
    stored.next_unregistered_scan = Header("scan-2", 2);
    stored.last_registration = Registered("scan-1", 1, true);
    EXPECT_TRUE(std::holds_alternative<step::Wait>(DecideStep(stored, false))) << state;
  }
}

TEST(MissionStep, AnUploadedScanIsRegisteredFirst) {
  for (const v1::MissionState state :
       {v1::MISSION_STATE_SCANNING, v1::MISSION_STATE_REGISTERING, v1::MISSION_STATE_PLANNING}) {
    StoredMissionState stored = InState(state);
    stored.next_unregistered_scan = Header("scan-2", 2);
    stored.last_registration = Registered("scan-1", 1, true);  // with no plan after it yet
    const Step next = DecideStep(stored, false);
    ASSERT_TRUE(std::holds_alternative<step::RegisterScan>(next)) << state;
    EXPECT_EQ(std::get<step::RegisterScan>(next).scan.scan_id(), "scan-2");
  }
}

TEST(MissionStep, MissionsWaitingForTheRobotWait) {
  for (const v1::MissionState state :
       {v1::MISSION_STATE_CREATED, v1::MISSION_STATE_SCANNING, v1::MISSION_STATE_MOVING}) {
    StoredMissionState stored = InState(state);
    stored.last_registration = Registered("scan-1", 1, true);
    EXPECT_TRUE(std::holds_alternative<step::Wait>(DecideStep(stored, false))) << state;
  }
  // Deciding, but nothing registered yet: waiting for the first scan.
  EXPECT_TRUE(std::holds_alternative<step::Wait>(DecideStep(InState(v1::MISSION_STATE_PLANNING), false)));
}

TEST(MissionStep, APassedRegistrationIsPlannedAfterAndAFailedOneRescanned) {
  StoredMissionState stored = InState(v1::MISSION_STATE_PLANNING);
  stored.last_registration = Registered("scan-3", 3, true);
  const Step plan = DecideStep(stored, false);
  ASSERT_TRUE(std::holds_alternative<step::PlanNextView>(plan));
  EXPECT_EQ(std::get<step::PlanNextView>(plan).last.header.scan_id(), "scan-3");

  stored = InState(v1::MISSION_STATE_REGISTERING);
  stored.last_registration = Registered("scan-4", 4, false);
  const Step rescan = DecideStep(stored, false);
  ASSERT_TRUE(std::holds_alternative<step::Rescan>(rescan));
  EXPECT_EQ(std::get<step::Rescan>(rescan).last.header.sequence(), 4u);
}

TEST(MissionStep, AStoredPlanNotYetFollowedIsFollowed) {
  StoredMissionState stored = InState(v1::MISSION_STATE_PLANNING);
  stored.last_registration = Registered("scan-3", 3, true);
  stored.plan_after_last = PlanOfKind("nbv", false);
  step::Transition transition = TransitionOf(DecideStep(stored, false));
  EXPECT_EQ(transition.to, v1::MISSION_STATE_MOVING);
  EXPECT_EQ(transition.reason, "moving to the next view");
  EXPECT_FALSE(transition.phase.has_value());

  stored.last_registration = Registered("scan-4", 4, false);
  stored.plan_after_last = PlanOfKind("rescan", false);
  transition = TransitionOf(DecideStep(stored, false));
  EXPECT_EQ(transition.to, v1::MISSION_STATE_MOVING);
  EXPECT_EQ(transition.reason, "rescan after a failed registration");

  // Once followed (the mission moved on), the same stored plan is no step.
  stored.mission.set_state(v1::MISSION_STATE_MOVING);
  EXPECT_TRUE(std::holds_alternative<step::Wait>(DecideStep(stored, false)));
}

TEST(MissionStep, AStopEndsTheStructuralPhaseOrTheMission) {
  v1::Mission mission = InState(v1::MISSION_STATE_PLANNING).mission;
  const v1::Plan stop = PlanOfKind("nbv", true, "coverage 95% reached").plan;
  // Without a MEP phase the mission completes with the plan's reason.
  step::Transition transition = TransitionAfterPlan(mission, stop, false);
  EXPECT_EQ(transition.to, v1::MISSION_STATE_COMPLETED);
  EXPECT_EQ(transition.reason, "coverage 95% reached");
  // The default applies when the mission does not say; a MEP phase follows the structural stop.
  transition = TransitionAfterPlan(mission, stop, true);
  EXPECT_EQ(transition.to, v1::MISSION_STATE_PLANNING);
  EXPECT_EQ(transition.reason, "structural phase done: coverage 95% reached");
  ASSERT_TRUE(transition.phase.has_value());
  EXPECT_EQ(*transition.phase, v1::PHASE_MEP);
  // The mission's own setting wins over the default.
  mission.mutable_settings()->set_mep_phase(false);
  EXPECT_EQ(TransitionAfterPlan(mission, stop, true).to, v1::MISSION_STATE_COMPLETED);
  // The MEP phase's stop completes the mission; a stop without a reason reads as coverage reached.
  mission.mutable_settings()->set_mep_phase(true);
  mission.set_phase(v1::PHASE_MEP);
  transition = TransitionAfterPlan(mission, PlanOfKind("nbv", true).plan, true);
  EXPECT_EQ(transition.to, v1::MISSION_STATE_COMPLETED);
  EXPECT_EQ(transition.reason, "coverage reached");
}

RegisteredScan Scan(const std::string& scan_id, std::uint32_t sequence) {
  RegisteredScan scan;
  scan.scan_id = scan_id;
  scan.sequence = sequence;
  return scan;
}

std::vector<std::string> IdsOf(const std::vector<RegisteredScan>& scans) {
  std::vector<std::string> ids;
  for (const RegisteredScan& scan : scans) ids.push_back(scan.scan_id);
  return ids;
}

TEST(MissionStep, TheScansAServiceMissesAreResentWholeIdsInSequenceOrder) {
  const std::vector<RegisteredScan> registered = {Scan("scan-1", 1), Scan("scan-2", 2), Scan("scan-10", 10)};
  EXPECT_EQ(IdsOf(ScansToResend({"scan-10", "scan-2"}, registered)), (std::vector<std::string>{"scan-2", "scan-10"}));
  EXPECT_EQ(IdsOf(ScansToResend({"scan-1"}, registered)), std::vector<std::string>{"scan-1"}) << "not scan-10";
  // A service that names none of ours lost its map: it gets every registered scan.
  EXPECT_EQ(IdsOf(ScansToResend({}, registered)), IdsOf(registered));
  EXPECT_EQ(IdsOf(ScansToResend({"scan-99"}, registered)), IdsOf(registered));
  ASSERT_NE(FindRegistered(registered, "scan-2"), nullptr);
  EXPECT_EQ(FindRegistered(registered, "scan-2")->sequence, 2u);
  EXPECT_EQ(FindRegistered(registered, "scan-3"), nullptr);
}

}  // namespace
}  // namespace vantage::mission
