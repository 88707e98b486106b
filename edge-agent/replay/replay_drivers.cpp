#include "replay/replay_drivers.hpp"

#include <stdexcept>
#include <string>

#include "replay/scan_file.hpp"

namespace vantage::replay {

ReplaySession::ReplaySession(const ReplaySettings& settings)
    : settings_(settings), entries_(LoadReplayFolder(settings)) {}

drivers::Scan ReplaySession::CaptureHere() {
  if (finished()) {
    throw std::out_of_range(settings_.folder + ": all " + std::to_string(entries_.size()) + " scans were replayed");
  }
  const ReplayEntry& entry = entries_[position_];
  drivers::Scan scan;
  scan.points = ReadScanFile(entry.path);
  scan.true_pose_world = entry.truth;
  scanned_here_ = true;
  return scan;
}

drivers::DriveResult ReplaySession::DriveToNext() {
  drivers::DriveResult result;
  if (!scanned_here_ || finished()) {
    result.reached = !finished();
    return result;
  }
  const Eigen::Vector3d from = entries_[position_].prior.translation();
  ++position_;
  scanned_here_ = false;
  if (finished()) {
    result.reached = false;
    return result;
  }
  result.distance_m = (entries_[position_].prior.translation() - from).head<2>().norm();
  return result;
}

Eigen::Isometry3d ReplaySession::OdometryPose() const {
  const std::size_t index = std::min(position_, entries_.size() - 1);
  return entries_[index].prior * Eigen::Translation3d(0.0, 0.0, -settings_.scanner_height_m);
}

drivers::Scan ReplayScanner::Capture(const drivers::ScanSettings&) { return session_.CaptureHere(); }

drivers::DriveResult ReplayBase::Drive(const std::vector<drivers::Waypoint>&) { return session_.DriveToNext(); }

Eigen::Isometry3d ReplayBase::OdometryPose() const { return session_.OdometryPose(); }

}  // namespace vantage::replay
