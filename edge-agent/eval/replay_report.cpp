#include "eval/replay_report.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "replay/pose_prior.hpp"

namespace vantage::eval {
namespace {

std::string Stem(const std::string& name) { return std::filesystem::path(name).stem().string(); }

void PoseColumns(std::ostringstream& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const Eigen::Vector3d t = pose.translation();
  char text[256];
  std::snprintf(text, sizeof text, "%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f", t.x(), t.y(), t.z(), q.w(), q.x(), q.y(),
                q.z());
  out << text;
}

std::vector<std::string> NonEmptyLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the ground-truth file");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos && line[line.find_first_not_of(" \t\r")] != '#') {
      lines.push_back(line);
    }
  }
  return lines;
}

}  // namespace

std::vector<Eigen::Isometry3d> ReadGroundTruth(const std::string& path, const std::vector<std::string>& names) {
  const std::vector<std::string> lines = NonEmptyLines(path);
  if (lines.empty()) throw std::runtime_error(path + ": the ground-truth file is empty");
  std::vector<Eigen::Isometry3d> truth;
  if (lines.front().find("scan") != std::string::npos) {
    // A CSV keyed by scan.
    std::map<std::string, Eigen::Isometry3d> by_stem;
    for (const auto& [scan, pose] : replay::ReadPoseCsv(path)) by_stem[Stem(scan)] = pose;
    for (const std::string& name : names) {
      const auto found = by_stem.find(Stem(name));
      if (found == by_stem.end()) throw std::runtime_error(path + ": no ground-truth pose for scan " + name);
      truth.push_back(found->second);
    }
    return truth;
  }
  if (lines.size() == names.size()) {
    // One pose per line, in the recordings' order.
    for (std::size_t i = 0; i < lines.size(); ++i) {
      truth.push_back(replay::ParsePose(lines[i], path + " line " + std::to_string(i + 1)));
    }
    return truth;
  }
  // A single pose, of the second recording in the first's frame.
  const Eigen::Isometry3d pose = replay::ReadPoseFile(path);
  if (names.size() != 2) {
    throw std::runtime_error(path + ": a single ground-truth pose fits a pair of scans, not " +
                             std::to_string(names.size()));
  }
  return {Eigen::Isometry3d::Identity(), pose};
}

void TieGroundTruth(std::vector<ReplayScanRow>& rows, const std::vector<Eigen::Isometry3d>& truth) {
  std::optional<Eigen::Isometry3d> mission_from_truth;
  for (std::size_t i = 0; i < rows.size() && i < truth.size(); ++i) {
    if (rows[i].registered) {
      mission_from_truth = rows[i].estimated_mission * truth[i].inverse();
      break;
    }
  }
  if (!mission_from_truth) return;
  for (std::size_t i = 0; i < rows.size() && i < truth.size(); ++i)
    rows[i].truth_mission = *mission_from_truth * truth[i];
}

std::string ReplayScansCsv(const std::vector<ReplayScanRow>& rows) {
  std::ostringstream out;
  out << "scan,est_x,est_y,est_z,est_qw,est_qx,est_qy,est_qz,true_x,true_y,true_z,true_qw,true_qx,true_qy,true_qz\n";
  for (const ReplayScanRow& row : rows) {
    out << row.scan << ',';
    if (row.registered) {
      PoseColumns(out, row.estimated_mission);
    } else {
      out << ",,,,,,";
    }
    out << ',';
    if (row.truth_mission) {
      PoseColumns(out, *row.truth_mission);
    } else {
      out << ",,,,,,";
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace vantage::eval
