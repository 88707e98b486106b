#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vantage/v1/mission.pb.h"
#include "vantage/v1/planner.pb.h"
#include "vantage/v1/scan.pb.h"

namespace vantage::mission {

// What the store reads back about a mission's scans and plans: plain values, so the pure logic in lib/ works on
// them without a database.

// A scan with a registration that passed its gate: what the orchestrator needs for priors and map lists.
struct RegisteredScan {
  std::string scan_id;
  std::uint32_t sequence = 0;
  v1::Pose odometry_pose;
  v1::Pose estimated_pose;  // mission frame
  v1::ScannerSettings scanner;
};

// The last scan that has a registration (passed or not), to decide what follows it.
struct LastRegistration {
  v1::ScanHeader header;
  v1::Pose estimated_pose;
  v1::RegistrationQuality quality;
  bool passed = false;
};

struct StoredPlan {
  v1::Plan plan;
  std::string kind;  // "nbv" from the planner, "rescan" after a failed registration
};

// What the store says about one mission, as much as deciding its next step needs.
struct StoredMissionState {
  v1::Mission mission;
  std::optional<v1::ScanHeader> next_unregistered_scan;  // the lowest-sequence complete scan with no registration
  std::optional<LastRegistration> last_registration;     // the last scan with a registration, passed or not
  std::optional<StoredPlan> plan_after_last;  // the plan stored after that scan in the mission's phase, if any
};

// Where the points of stored scans come from (the store, in the service; anything in a test).
class ChunkSource {
 public:
  virtual ~ChunkSource() = default;
  virtual std::vector<v1::PackedCloud> LoadChunks(const std::string& scan_id) = 0;
};

}  // namespace vantage::mission
