#pragma once

#include <fstream>
#include <string>

namespace vantage::mission {

// An export is written beside its final name and renamed into place once complete, so a failed or interrupted export
// leaves no half file where a download would find it (and an existing file stays as it was).
class PartialFile {
 public:
  explicit PartialFile(const std::string& path);  // throws std::runtime_error when it cannot be created
  ~PartialFile();
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;

  std::ofstream& stream() { return stream_; }
  // Flushes, checks every write succeeded and renames onto the final path; throws std::runtime_error otherwise.
  void Commit();

 private:
  std::string path_;
  std::string partial_path_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace vantage::mission
