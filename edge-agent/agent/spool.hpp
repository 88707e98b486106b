#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vantage/v1/geometry.pb.h"
#include "vantage/v1/robot_gateway.pb.h"
#include "vantage/v1/scan.pb.h"

namespace vantage::agent {

// A scan ready to upload: its header, its packed chunks and its encoded thermal shots (header.thermal_shot_count).
struct SpooledScan {
  v1::ScanHeader header;
  std::vector<v1::PackedCloud> chunks;
  std::vector<v1::ThermalShot> thermal_shots;
};

// The UploadScan stream of a spooled scan: the header on the first message, every chunk, then every thermal shot; at
// least one message (the header alone for a scan without points).
std::size_t UploadMessageCount(const SpooledScan& scan);
v1::UploadScanRequest UploadMessage(const SpooledScan& scan, std::size_t index);

// Scans on disk until the cloud has acknowledged them, so neither an agent restart nor an unreachable cloud loses one.
class Spool {
 public:
  explicit Spool(std::filesystem::path directory);

  // Writes atomically (temporary file, then rename) and returns the file's path.
  std::filesystem::path Write(const SpooledScan& scan) const;
  SpooledScan Read(const std::filesystem::path& path) const;
  // Spooled scans, oldest sequence first.
  std::vector<std::filesystem::path> Pending() const;
  void Remove(const std::filesystem::path& path) const;
  // Moves a scan the cloud refuses for good out of the way, keeping it for inspection.
  void Reject(const std::filesystem::path& path) const;

  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
};

}  // namespace vantage::agent
