#pragma once

#include <vector>

#include "mission/lib/mission_records.hpp"
#include "vantage/v1/mission.pb.h"

namespace vantage::mission {

// Goals the robot was sent to and did not reach: a plan's next pose farther than `reached_within_m` (in the plane)
// from where the next registered scan was taken. The base may stop short where the world does not let it through, or
// the scan there may not register; either way the planner must not choose the goal again, or the mission repeats it.
std::vector<v1::Pose2D> UnreachedGoals(const std::vector<v1::Plan>& plans,
                                       const std::vector<RegisteredScan>& registered, double reached_within_m);

}  // namespace vantage::mission
