#include <gtest/gtest.h>

#include "mission/lib/state_machine.hpp"

namespace vantage::mission {
namespace {

using S = v1::MissionState;

TEST(MissionStateMachine, TheScanLoopIsAllowedInOrder) {
  const std::vector<S> loop = {v1::MISSION_STATE_CREATED,     v1::MISSION_STATE_SCANNING, v1::MISSION_STATE_REGISTERING,
                               v1::MISSION_STATE_PLANNING,    v1::MISSION_STATE_MOVING,   v1::MISSION_STATE_SCANNING,
                               v1::MISSION_STATE_REGISTERING, v1::MISSION_STATE_PLANNING, v1::MISSION_STATE_COMPLETED};
  for (std::size_t i = 1; i < loop.size(); ++i) {
    EXPECT_NO_THROW(CheckTransition(loop[i - 1], loop[i])) << StateName(loop[i - 1]) << " -> " << StateName(loop[i]);
  }
}

TEST(MissionStateMachine, SkippingAStepIsRejectedWithBothStatesNamed) {
  try {
    CheckTransition(v1::MISSION_STATE_CREATED, v1::MISSION_STATE_PLANNING);
    FAIL() << "created -> planning must be rejected";
  } catch (const TransitionError& error) {
    EXPECT_EQ(std::string(error.what()), "a mission cannot go from created to planning");
  }
  EXPECT_FALSE(IsAllowed(v1::MISSION_STATE_SCANNING, v1::MISSION_STATE_MOVING));
  EXPECT_FALSE(IsAllowed(v1::MISSION_STATE_MOVING, v1::MISSION_STATE_PLANNING));
  EXPECT_FALSE(IsAllowed(v1::MISSION_STATE_CREATED, v1::MISSION_STATE_COMPLETED));
  EXPECT_FALSE(IsAllowed(v1::MISSION_STATE_UNSPECIFIED, v1::MISSION_STATE_CREATED));
}

TEST(MissionStateMachine, TerminalStatesAreFinal) {
  for (const S terminal : {v1::MISSION_STATE_COMPLETED, v1::MISSION_STATE_ABORTED, v1::MISSION_STATE_FAILED}) {
    EXPECT_TRUE(IsTerminal(terminal));
    EXPECT_FALSE(AcceptsUploads(terminal));
    for (int to = v1::MISSION_STATE_CREATED; to <= v1::MISSION_STATE_PAUSED; ++to) {
      if (to == terminal) continue;
      EXPECT_THROW(CheckTransition(terminal, static_cast<S>(to)), TransitionError);
    }
  }
  try {
    CheckTransition(v1::MISSION_STATE_COMPLETED, v1::MISSION_STATE_ABORTED);
    FAIL() << "completed -> aborted must be rejected";
  } catch (const TransitionError& error) {
    EXPECT_EQ(std::string(error.what()), "mission is already completed; it cannot become aborted");
  }
}

TEST(MissionStateMachine, EveryActiveStateCanBeAbortedFailedOrPaused) {
  for (const S from : {v1::MISSION_STATE_CREATED, v1::MISSION_STATE_SCANNING, v1::MISSION_STATE_REGISTERING,
                       v1::MISSION_STATE_PLANNING, v1::MISSION_STATE_MOVING}) {
    EXPECT_TRUE(IsAllowed(from, v1::MISSION_STATE_ABORTED)) << StateName(from);
    EXPECT_TRUE(IsAllowed(from, v1::MISSION_STATE_FAILED)) << StateName(from);
    EXPECT_TRUE(IsAllowed(from, v1::MISSION_STATE_PAUSED)) << StateName(from);
    EXPECT_TRUE(IsAllowed(v1::MISSION_STATE_PAUSED, from)) << StateName(from);
  }
}

TEST(MissionStateMachine, AFailedRegistrationSendsTheRobotBackToMove) {
  EXPECT_TRUE(IsAllowed(v1::MISSION_STATE_REGISTERING, v1::MISSION_STATE_MOVING));
}

TEST(MissionStateMachine, RepeatingAStepIsHarmless) {
  for (int state = v1::MISSION_STATE_CREATED; state <= v1::MISSION_STATE_PAUSED; ++state) {
    EXPECT_NO_THROW(CheckTransition(static_cast<S>(state), static_cast<S>(state)));
  }
}

TEST(MissionStateMachine, StatesAndPhasesAreNamedInLowerCase) {
  EXPECT_EQ(StateName(v1::MISSION_STATE_REGISTERING), "registering");
  EXPECT_EQ(StateName(v1::MISSION_STATE_PAUSED), "paused");
  EXPECT_EQ(StateName(v1::MISSION_STATE_UNSPECIFIED), "unspecified");
  EXPECT_EQ(StateName(static_cast<S>(42)), "unspecified") << "a value the proto does not know";
  EXPECT_EQ(PhaseName(v1::PHASE_STRUCTURAL), "structural");
  EXPECT_EQ(PhaseName(v1::PHASE_MEP), "mep");
  EXPECT_EQ(PhaseName(v1::PHASE_UNSPECIFIED), "unspecified");
}

TEST(MissionStateMachine, UploadsOnlyWhenTheRobotIsToScan) {
  EXPECT_TRUE(AcceptsUploads(v1::MISSION_STATE_CREATED));
  EXPECT_TRUE(AcceptsUploads(v1::MISSION_STATE_SCANNING));
  EXPECT_TRUE(AcceptsUploads(v1::MISSION_STATE_MOVING));
  EXPECT_FALSE(AcceptsUploads(v1::MISSION_STATE_REGISTERING));
  EXPECT_FALSE(AcceptsUploads(v1::MISSION_STATE_PLANNING));
  EXPECT_FALSE(AcceptsUploads(v1::MISSION_STATE_PAUSED));
}

}  // namespace
}  // namespace vantage::mission
