#include "vantage/geometry/file_names.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace vantage {

std::string LowerCaseExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace vantage
