#pragma once

#include <string>

#include "vantage/rpc/flags.hpp"
#include "vantage/v1/fleet.grpc.pb.h"

namespace vantage {

// vantage-ctl calibrate: a calibration mission for the robot (one scan where it stands, of MoPATD's targets), watched
// to its end; prints the stored calibration's reprojection error as one JSON line. Exit 0 only when calibrated.
int CalibrateRobot(v1::Fleet::Stub& fleet, const std::string& token, const Flags& flags, const std::string& robot_id);
// vantage-ctl calibration: the robot's stored calibration as one JSON line.
int PrintCalibration(v1::Fleet::Stub& fleet, const std::string& token, const std::string& robot_id);
// vantage-ctl thermal: the mission's thermal results as files in --out-dir: thermal.ply, anomalies.json, doors.json,
// orthoimages/<plane_id>.png; prints what it wrote as one JSON line.
int WriteThermalFiles(v1::Fleet::Stub& fleet, const std::string& token, const std::string& mission_id,
                      const std::string& out_dir);

}  // namespace vantage
