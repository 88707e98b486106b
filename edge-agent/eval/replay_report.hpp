#pragma once

// The results of a replayed mission (real scans, no simulated world): scans.csv named by the recordings' files, and
// each registered pose against a ground truth when one is given.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace vantage::eval {

struct ReplayScanRow {
  std::string scan;  // the recording's file name without its extension
  bool registered = false;
  Eigen::Isometry3d estimated_mission = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> truth_mission;  // the ground truth carried into the mission frame (see below)
  bool passed = false;
  std::string reason;  // the quality gate's, when it rejected the scan
};

// The ground-truth pose of each recording, in the order of `names` (file names or stems), from a file in any layout
// the replay priors use: a CSV keyed by scan (replay::ReadPoseCsv), one pose per line in the recordings' order
// (KITTI's poses.txt), or a single pose (a pair's T_first_second: the first recording at identity). Throws
// std::runtime_error naming the file when a recording has no pose in it or the layout fits none.
std::vector<Eigen::Isometry3d> ReadGroundTruth(const std::string& path, const std::vector<std::string>& names);

// Ground truth lives in its own frame; the mission's is the first scan's normalized one. Both are tied at the first
// registered scan: truth_mission(i) = estimated(first) · truth(first)⁻¹ · truth(i), so that scan's error is 0 by
// construction and every other scan's error is its registration error relative to it.
void TieGroundTruth(std::vector<ReplayScanRow>& rows, const std::vector<Eigen::Isometry3d>& truth);

// The same columns as a simulated mission's scans.csv; true_* empty without ground truth, est_* empty when the scan
// was not registered.
std::string ReplayScansCsv(const std::vector<ReplayScanRow>& rows);

}  // namespace vantage::eval
