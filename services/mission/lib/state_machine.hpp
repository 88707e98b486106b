#pragma once

#include <stdexcept>
#include <string>

#include "vantage/v1/mission.pb.h"

namespace vantage::mission {

// A transition the mission's life cycle does not allow; the API answers it with FAILED_PRECONDITION.
struct TransitionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The stop-scan-plan-go loop (BIMBot 3.2): created → scanning → registering → planning → moving → scanning … →
// completed | aborted | failed, with paused as a detour from any active state.
bool IsTerminal(v1::MissionState state);
// States in which the robot may upload a scan: it has been told to scan, or is about to be.
bool AcceptsUploads(v1::MissionState state);
bool IsAllowed(v1::MissionState from, v1::MissionState to);
// Throws TransitionError naming both states when the transition is not allowed. Staying in a state is allowed
// (and changes nothing) so that repeating a step after a restart is harmless.
void CheckTransition(v1::MissionState from, v1::MissionState to);
// "scanning" for MISSION_STATE_SCANNING, and so on.
std::string StateName(v1::MissionState state);
std::string PhaseName(v1::Phase phase);

}  // namespace vantage::mission
