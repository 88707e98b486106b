#include "replay/replay_folder.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "replay/pose_prior.hpp"
#include "replay/scan_file.hpp"

namespace vantage::replay {
namespace fs = std::filesystem;

bool NaturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i_end = i, j_end = j;
      while (i_end < a.size() && std::isdigit(static_cast<unsigned char>(a[i_end]))) ++i_end;
      while (j_end < b.size() && std::isdigit(static_cast<unsigned char>(b[j_end]))) ++j_end;
      // Compare the runs as numbers without converting: strip leading zeros, then longer is larger.
      std::string_view x(a.data() + i, i_end - i), y(b.data() + j, j_end - j);
      x.remove_prefix(std::min(x.find_first_not_of('0'), x.size()));
      y.remove_prefix(std::min(y.find_first_not_of('0'), y.size()));
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = i_end;
      j = j_end;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::vector<ReplayEntry> LoadReplayFolder(const ReplaySettings& settings) {
  const fs::path folder = settings.folder;
  if (!fs::is_directory(folder)) throw std::runtime_error(settings.folder + ": not a folder");
  std::vector<std::string> scan_names;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && IsScanFile(entry.path().string())) scan_names.push_back(entry.path().filename());
  }
  std::sort(scan_names.begin(), scan_names.end(), NaturalLess);

  std::string csv = settings.poses_csv;
  if (csv.empty() && fs::exists(folder / "poses.csv")) csv = (folder / "poses.csv").string();
  std::vector<ReplayEntry> entries;
  if (!csv.empty()) {
    for (const auto& [scan, prior] : ReadPoseCsv(csv)) {
      // The CSV may name a scan by its file name or by its stem.
      const auto match = std::find_if(scan_names.begin(), scan_names.end(), [&](const std::string& name) {
        return name == scan || fs::path(name).stem() == scan;
      });
      if (match == scan_names.end()) {
        throw std::runtime_error(csv + ": scan '" + scan + "' has no scan file in " + settings.folder);
      }
      entries.push_back({*match, (folder / *match).string(), prior, std::nullopt});
    }
  } else {
    for (const std::string& name : scan_names) {
      const fs::path pose = folder / (fs::path(name).stem().string() + ".pose");
      if (!fs::exists(pose)) {
        throw std::runtime_error(settings.folder + ": scan " + name + " has no pose prior (" +
                                 pose.filename().string() + " or a poses.csv)");
      }
      entries.push_back({name, (folder / name).string(), ReadPoseFile(pose.string()), std::nullopt});
    }
  }
  if (entries.empty()) {
    throw std::runtime_error(settings.folder + ": no scans (.ply, .pcd, .xyz, .pts or .3d files" +
                             (csv.empty() ? std::string(")") : " listed in " + csv + ")"));
  }
  for (ReplayEntry& entry : entries) {
    const fs::path truth = folder / (fs::path(entry.name).stem().string() + ".truth");
    if (fs::exists(truth)) entry.truth = ReadPoseFile(truth.string());
  }
  return entries;
}

}  // namespace vantage::replay
