#include "replay/scan_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "replay/pcd.hpp"
#include "replay/xyz_text.hpp"
#include "vantage/wire/ply.hpp"

#include "vantage/geometry/file_names.hpp"

namespace vantage::replay {

bool IsScanFile(const std::string& path) {
  const std::string extension = LowerCaseExtension(path);
  return extension == ".ply" || extension == ".pcd" || extension == ".xyz" || extension == ".pts" || extension == ".3d";
}

PointCloud ReadScanFile(const std::string& path) {
  const std::string extension = LowerCaseExtension(path);
  if (extension == ".ply") return ReadPly(path);
  if (extension == ".pcd") return ReadPcd(path);
  if (extension == ".xyz" || extension == ".pts" || extension == ".3d") return ReadXyzText(path);
  throw std::runtime_error(path + ": not a scan file (expected .ply, .pcd, .xyz, .pts or .3d)");
}

}  // namespace vantage::replay
