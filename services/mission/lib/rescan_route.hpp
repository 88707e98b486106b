#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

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

}  // namespace vantage::mission
