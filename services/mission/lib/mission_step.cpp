#include "mission/lib/mission_step.hpp"

#include <algorithm>

#include "mission/lib/state_machine.hpp"

namespace vantage::mission {

Step DecideStep(const StoredMissionState& stored, bool mep_phase_by_default) {
  const v1::MissionState state = stored.mission.state();
  if (IsTerminal(state) || state == v1::MISSION_STATE_PAUSED) return step::Wait{};
  // Registering and planning are the service's own steps; the others wait for the robot, except that a scan it has
  // uploaded is registered first.
  const bool deciding = state == v1::MISSION_STATE_REGISTERING || state == v1::MISSION_STATE_PLANNING;
  if (stored.next_unregistered_scan && (deciding || state == v1::MISSION_STATE_SCANNING)) {
    return step::RegisterScan{*stored.next_unregistered_scan};
  }
  if (!deciding || !stored.last_registration) return step::Wait{};
  const LastRegistration& last = *stored.last_registration;
  if (!stored.plan_after_last) {
    // A plan exists for every registered scan once it has been followed; none yet means this step is due.
    if (last.passed) return step::PlanNextView{last};
    return step::Rescan{last};
  }
  // The plan was stored but the process stopped before the mission followed it.
  if (stored.plan_after_last->kind == "rescan") {
    return step::Transition{v1::MISSION_STATE_MOVING, "rescan after a failed registration", std::nullopt};
  }
  return TransitionAfterPlan(stored.mission, stored.plan_after_last->plan, mep_phase_by_default);
}

step::Transition TransitionAfterPlan(const v1::Mission& mission, const v1::Plan& plan, bool mep_phase_by_default) {
  if (!plan.stop()) return {v1::MISSION_STATE_MOVING, "moving to the next view", std::nullopt};
  const bool mep_phase = mission.settings().has_mep_phase() ? mission.settings().mep_phase() : mep_phase_by_default;
  if (mep_phase && mission.phase() == v1::PHASE_STRUCTURAL) {
    // The structural map is complete; the next plan is made in the MEP phase from the same scans.
    return {v1::MISSION_STATE_PLANNING, "structural phase done: " + plan.stop_reason(), v1::PHASE_MEP};
  }
  return {v1::MISSION_STATE_COMPLETED, plan.stop_reason().empty() ? "coverage reached" : plan.stop_reason(),
          std::nullopt};
}

const RegisteredScan* FindRegistered(const std::vector<RegisteredScan>& scans, const std::string& id) {
  for (const RegisteredScan& scan : scans) {
    if (scan.scan_id == id) return &scan;
  }
  return nullptr;
}

std::vector<RegisteredScan> ScansToResend(const std::vector<std::string>& named_missing,
                                          const std::vector<RegisteredScan>& registered) {
  std::vector<RegisteredScan> resend;
  for (const RegisteredScan& scan : registered) {
    if (std::find(named_missing.begin(), named_missing.end(), scan.scan_id) != named_missing.end()) {
      resend.push_back(scan);
    }
  }
  return resend.empty() ? registered : resend;
}

}  // namespace vantage::mission
