#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace vantage::agent {

// A small `key=value` file that survives restarts (robot id, last acknowledged scan, the simulator's pose).
// Saved atomically (temporary file, then rename).
class StateFile {
 public:
  explicit StateFile(std::filesystem::path path);

  std::string Get(const std::string& key, const std::string& fallback = "") const;
  void Set(const std::string& key, const std::string& value);
  void Save() const;
  bool Has(const std::string& key) const { return values_.contains(key); }

 private:
  std::filesystem::path path_;
  std::map<std::string, std::string> values_;
};

}  // namespace vantage::agent
