#include "replay/scan_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "replay/pcd.hpp"
#include "replay/xyz_text.hpp"
#include "vantage/common/ply.hpp"

namespace vantage::replay {
namespace {

std::string LowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

bool IsScanFile(const std::string& path) {
  const std::string extension = LowerExtension(path);
  return extension == ".ply" || extension == ".pcd" || extension == ".xyz" || extension == ".pts" || extension == ".3d";
}

PointCloud ReadScanFile(const std::string& path) {
  const std::string extension = LowerExtension(path);
  if (extension == ".ply") return ReadPly(path);
  if (extension == ".pcd") return ReadPcd(path);
  if (extension == ".xyz" || extension == ".pts" || extension == ".3d") return ReadXyzText(path);
  throw std::runtime_error(path + ": not a scan file (expected .ply, .pcd, .xyz, .pts or .3d)");
}

}  // namespace vantage::replay
