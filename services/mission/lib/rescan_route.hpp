#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "mission/lib/mission_records.hpp"

#include "vantage/v1/mission.pb.h"

namespace vantage::mission {

// Where a robot goes to rescan after `failures` consecutive scans failed registration: back along the planned path
// that led it away from the last registered scan, to the point 1/2^failures of the path's length from its start.
// A view that could not be registered saw too little of the map; the map was built where the path began, so each
// retreat halves the distance to it. Returns the route from the path's far part back to that point (each waypoint
// facing the way of travel), or nothing when the path has no length.
std::vector<v1::Pose2D> RetreatAlongPath(const std::vector<v1::Pose2D>& path, std::uint32_t failures);

// Where to rescan when there is no path to retreat along: `nudge_m` sideways from `prior` (where odometry says the
// failed scan was; its pose estimate is not to be trusted), to the left after an odd number of failures and to the
// right after an even one, so repeated failures do not walk off in one direction. Faces the way `prior` faces.
v1::Pose2D Sidestep(const Eigen::Isometry3d& prior, std::uint32_t failures, double nudge_m);

// The length of a route in the plane, waypoint to waypoint.
double RouteLength(const std::vector<v1::Pose2D>& route);

struct RescanPlan {
  v1::Plan plan;          // kind "rescan": where to go, after the failed scan, in the mission's phase
  bool retreats = false;  // back along the path that led away from the map; else a sidestep (or nothing to go by)
};

// The plan after the scan `failed` failed registration for the `failures`-th time in a row: back along `away` (the
// NBV plan that led from the last registered scan, if that is what it was), else a sidestep from where odometry puts
// the failed scan. With nothing registered yet it rescans where it stands.
RescanPlan PlanRescan(const v1::Mission& mission, const LastRegistration& failed,
                      const std::vector<RegisteredScan>& registered, const std::optional<StoredPlan>& away,
                      std::uint32_t failures, double nudge_m);

}  // namespace vantage::mission
