#pragma once

#include <cstdint>
#include <vector>

#include "vantage/v1/mission.pb.h"

namespace vantage::mission {

// Where a robot goes to rescan after `failures` consecutive scans failed registration: back along the planned path
// that led it away from the last registered scan, to the point 1/2^failures of the path's length from its start.
// A view that could not be registered saw too little of the map; the map was built where the path began, so each
// retreat halves the distance to it. Returns the route from the path's far part back to that point (each waypoint
// facing the way of travel), or nothing when the path has no length.
std::vector<v1::Pose2D> RetreatAlongPath(const std::vector<v1::Pose2D>& path, std::uint32_t failures);

}  // namespace vantage::mission
