#include "mission/lib/state_machine.hpp"

#include <algorithm>
#include <cctype>
#include <initializer_list>

namespace vantage::mission {
namespace {

using S = v1::MissionState;

bool OneOf(S state, std::initializer_list<S> states) {
  return std::find(states.begin(), states.end(), state) != states.end();
}

// "scanning" for MISSION_STATE_SCANNING: the proto's own value names are the API's, lower-cased; a value the proto
// does not know has no name and reads "unspecified".
std::string LowerCaseAfter(const std::string& enum_name, const std::string& prefix) {
  if (enum_name.rfind(prefix, 0) != 0) return "unspecified";
  std::string name = enum_name.substr(prefix.size());
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

}  // namespace

bool IsTerminal(S state) {
  return OneOf(state, {v1::MISSION_STATE_COMPLETED, v1::MISSION_STATE_ABORTED, v1::MISSION_STATE_FAILED});
}

bool AcceptsUploads(S state) {
  return OneOf(state, {v1::MISSION_STATE_CREATED, v1::MISSION_STATE_SCANNING, v1::MISSION_STATE_MOVING});
}

bool IsAllowed(S from, S to) {
  if (from == v1::MISSION_STATE_UNSPECIFIED || to == v1::MISSION_STATE_UNSPECIFIED) return false;
  if (from == to) return true;
  if (IsTerminal(from)) return false;
  // Any active mission can be stopped by an operator or fail.
  if (OneOf(to, {v1::MISSION_STATE_ABORTED, v1::MISSION_STATE_FAILED, v1::MISSION_STATE_PAUSED})) return true;
  switch (from) {
    case v1::MISSION_STATE_CREATED:
      return to == v1::MISSION_STATE_SCANNING;
    case v1::MISSION_STATE_SCANNING:
      return to == v1::MISSION_STATE_REGISTERING;
    case v1::MISSION_STATE_REGISTERING:
      // moving: the scan failed its quality gate and the robot rescans from another pose.
      return OneOf(to, {v1::MISSION_STATE_PLANNING, v1::MISSION_STATE_MOVING});
    case v1::MISSION_STATE_PLANNING:
      return OneOf(to, {v1::MISSION_STATE_MOVING, v1::MISSION_STATE_COMPLETED});
    case v1::MISSION_STATE_MOVING:
      return to == v1::MISSION_STATE_SCANNING;
    case v1::MISSION_STATE_PAUSED:
      // Resuming returns to any active step; the orchestrator works out which from the stored scans and plans.
      return OneOf(to, {v1::MISSION_STATE_CREATED, v1::MISSION_STATE_SCANNING, v1::MISSION_STATE_REGISTERING,
                        v1::MISSION_STATE_PLANNING, v1::MISSION_STATE_MOVING});
    default:
      return false;
  }
}

void CheckTransition(S from, S to) {
  if (IsAllowed(from, to)) return;
  if (IsTerminal(from)) {
    throw TransitionError("mission is already " + StateName(from) + "; it cannot become " + StateName(to));
  }
  throw TransitionError("a mission cannot go from " + StateName(from) + " to " + StateName(to));
}

std::string StateName(S state) { return LowerCaseAfter(v1::MissionState_Name(state), "MISSION_STATE_"); }

std::string PhaseName(v1::Phase phase) { return LowerCaseAfter(v1::Phase_Name(phase), "PHASE_"); }

}  // namespace vantage::mission
