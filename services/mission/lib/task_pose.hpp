#pragma once

#include <Eigen/Geometry>

#include "mission/lib/mission_records.hpp"
#include "vantage/v1/geometry.pb.h"

namespace vantage::mission {

// T_odom_mission = T_odom_scanner(last) · T_mission_scanner(last)⁻¹: maps mission-frame waypoints into the frame
// the base's odometry reports, from the last registered scan.
v1::Pose OdomFromMission(const RegisteredScan& last);

// The registration prior of a new scan: T_mission(prev) · T_odom(prev)⁻¹ · T_odom(this), i.e. the odometry motion
// since the previous registered scan applied to that scan's refined pose.
Eigen::Isometry3d PriorFromOdometry(const RegisteredScan& previous, const v1::Pose& odometry_pose);

}  // namespace vantage::mission
