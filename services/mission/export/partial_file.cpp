#include "mission/export/partial_file.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace vantage::mission {

PartialFile::PartialFile(const std::string& path) : path_(path), partial_path_(path + ".part") {
  stream_.open(partial_path_, std::ios::binary | std::ios::trunc);
  if (!stream_) throw std::runtime_error("export: cannot create " + partial_path_);
}

PartialFile::~PartialFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;
  std::filesystem::remove(partial_path_, ignored);
}

void PartialFile::Commit() {
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  stream_.close();
  if (!written || stream_.fail()) throw std::runtime_error("export: writing " + partial_path_ + " failed");
  std::error_code error;
  std::filesystem::rename(partial_path_, path_, error);
  if (error)
    throw std::runtime_error("export: cannot rename " + partial_path_ + " to " + path_ + ": " + error.message());
  committed_ = true;
}

}  // namespace vantage::mission
