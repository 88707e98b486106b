#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/geometry/scanner_defaults.hpp"

namespace vantage::replay {

// Where the scans are and where their pose priors come from.
struct ReplaySettings {
  std::string folder;
  // A CSV of priors (see ReadPoseCsv): it lists the scans to replay, in its order, by file name or stem. Empty:
  // `poses.csv` in the folder when there is one; otherwise every scan file of the folder in natural name order
  // (scan2 before scan10), each with a `<stem>.pose` file beside it.
  std::string poses_csv;
  // The base's odometry pose is the scanner's prior lowered by the mast height (drivers::ScannerPoseOnBase).
  double scanner_height_m = kDefaultScannerHeightM;
};

struct ReplayEntry {
  std::string name;  // file name within the folder
  std::string path;
  Eigen::Isometry3d prior = Eigen::Isometry3d::Identity();  // scanner pose, in the odometry frame of the recording
  std::optional<Eigen::Isometry3d> truth;                   // from a `<stem>.truth` file, when the archive has one
};

// Lists the scans of a replay folder with their priors; reads no point data. Throws std::runtime_error naming the
// folder, file or line at fault: a missing folder, no scans, a scan without a prior, a prior without a scan.
std::vector<ReplayEntry> LoadReplayFolder(const ReplaySettings& settings);

// Name order with digit runs compared as numbers.
bool NaturalLess(const std::string& a, const std::string& b);

}  // namespace vantage::replay
