#pragma once

#include <cstddef>
#include <vector>

#include "drivers/base.hpp"
#include "drivers/scanner.hpp"
#include "replay/replay_folder.hpp"

namespace vantage::replay {

// Real scans played back through the driver interfaces: the base "drives" from one recorded scan position to the
// next, whatever path it is given, and reports the recorded prior as its odometry; the scanner returns the scan
// recorded there. Scan files are read on capture, so a long archive is not held in memory.
class ReplaySession {
 public:
  explicit ReplaySession(const ReplaySettings& settings);

  const std::vector<ReplayEntry>& entries() const { return entries_; }
  const ReplaySettings& settings() const { return settings_; }
  // Index of the recorded position the base stands at; entries().size() once it has driven past the last one.
  std::size_t position() const { return position_; }
  bool finished() const { return position_ >= entries_.size(); }

  drivers::Scan CaptureHere();
  drivers::DriveResult DriveToNext();
  Eigen::Isometry3d OdometryPose() const;

 private:
  ReplaySettings settings_;
  std::vector<ReplayEntry> entries_;
  std::size_t position_ = 0;
  bool scanned_here_ = false;
};

class ReplayScanner : public drivers::Scanner {
 public:
  explicit ReplayScanner(ReplaySession& session) : session_(session) {}
  // The recorded scan, as recorded: the scan settings cannot change data already taken. Throws std::out_of_range
  // once every scan was replayed, std::runtime_error for a bad file.
  drivers::Scan Capture(const drivers::ScanSettings& settings) override;

 private:
  ReplaySession& session_;
};

class ReplayBase : public drivers::Base {
 public:
  explicit ReplayBase(ReplaySession& session) : session_(session) {}
  // Moves to the next recorded position once the current one was scanned; not reached past the last one.
  drivers::DriveResult Drive(const std::vector<drivers::Waypoint>& path_in_odom) override;
  Eigen::Isometry3d OdometryPose() const override;

 private:
  ReplaySession& session_;
};

}  // namespace vantage::replay
