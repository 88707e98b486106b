#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mission/lib/mission_records.hpp"
#include "vantage/v1/mission.pb.h"

namespace vantage::mission {

// The orchestrator's next step for a mission; every step is idempotent, so repeating one after a restart is harmless.
namespace step {
// Nothing to do until something changes (the robot uploads, an operator resumes, ...).
struct Wait {};
struct RegisterScan {
  v1::ScanHeader scan;
};
// The last scan registered: ask the planner for the next view.
struct PlanNextView {
  LastRegistration last;
};
// The last scan failed registration: send the robot to rescan from a pose nearer the map.
struct Rescan {
  LastRegistration last;
};
// Move the mission on (to follow a stored plan, end it, or begin the next phase).
struct Transition {
  v1::MissionState to;
  std::string reason;
  std::optional<v1::Phase> phase;
};
}  // namespace step
using Step = std::variant<step::Wait, step::RegisterScan, step::PlanNextView, step::Rescan, step::Transition>;

// The next step from the stored state. `mep_phase_by_default` is used when the mission's settings do not say whether
// a MEP phase follows the structural one.
Step DecideStep(const StoredMissionState& stored, bool mep_phase_by_default);

// Where a plan takes the mission: moving to its next view, on to the MEP phase after the structural stop (when the
// mission has one), or completed.
step::Transition TransitionAfterPlan(const v1::Mission& mission, const v1::Plan& plan, bool mep_phase_by_default);

// The registered scan with this id, or null.
const RegisteredScan* FindRegistered(const std::vector<RegisteredScan>& scans, const std::string& id);

// The registered scans to send again to a service that answered FAILED_PRECONDITION naming `named_missing` (the
// `missing_scan_ids` of the response it put in the status details), in sequence order; all of them when it named
// none of ours (it lost its map).
std::vector<RegisteredScan> ScansToResend(const std::vector<std::string>& named_missing,
                                          const std::vector<RegisteredScan>& registered);

}  // namespace vantage::mission
