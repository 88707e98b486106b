#include "agent/spool.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace vantage::agent {
namespace {

constexpr char kMagic[] = "VANTAGE-SPOOL-1\n";
constexpr char kExtension[] = ".scan";

void WriteMessage(std::ofstream& out, const google::protobuf::MessageLite& message) {
  const std::string bytes = message.SerializeAsString();
  const std::uint64_t size = bytes.size();
  out.write(reinterpret_cast<const char*>(&size), sizeof size);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

bool ReadMessage(std::ifstream& in, google::protobuf::MessageLite& message) {
  std::uint64_t size = 0;
  if (!in.read(reinterpret_cast<char*>(&size), sizeof size)) return false;
  if (size > (1ull << 31)) throw std::runtime_error("spool file has an implausible record size");
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) throw std::runtime_error("spool file is truncated");
  if (!message.ParseFromString(bytes)) throw std::runtime_error("spool file holds a malformed record");
  return true;
}

}  // namespace

Spool::Spool(std::filesystem::path directory) : directory_(std::move(directory)) {
  std::filesystem::create_directories(directory_);
}

std::filesystem::path Spool::Write(const SpooledScan& scan) const {
  char name[64];
  std::snprintf(name, sizeof name, "%08u-", scan.header.sequence());
  const std::filesystem::path path = directory_ / (name + scan.header.scan_id() + kExtension);
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(kMagic, sizeof kMagic - 1);
    WriteMessage(out, scan.header);
    for (const v1::PackedCloud& chunk : scan.chunks) WriteMessage(out, chunk);
    // After the chunks, so a spool file of a scan without a camera reads as before.
    for (const v1::ThermalShot& shot : scan.thermal_shots) WriteMessage(out, shot);
    out.flush();
    if (!out) throw std::runtime_error("cannot write the spool file " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
  return path;
}

SpooledScan Spool::Read(const std::filesystem::path& path) const {
  std::ifstream in(path, std::ios::binary);
  std::string magic(sizeof kMagic - 1, '\0');
  if (!in.read(magic.data(), static_cast<std::streamsize>(magic.size())) || magic != kMagic) {
    throw std::runtime_error(path.string() + " is not a spooled scan");
  }
  SpooledScan scan;
  if (!ReadMessage(in, scan.header)) throw std::runtime_error(path.string() + " has no header");
  for (v1::PackedCloud chunk; scan.chunks.size() < scan.header.chunk_count() && ReadMessage(in, chunk);)
    scan.chunks.push_back(chunk);
  if (scan.chunks.size() != scan.header.chunk_count()) {
    throw std::runtime_error(path.string() + " holds " + std::to_string(scan.chunks.size()) + " chunks, expected " +
                             std::to_string(scan.header.chunk_count()));
  }
  for (v1::ThermalShot shot; ReadMessage(in, shot);) scan.thermal_shots.push_back(shot);
  if (scan.thermal_shots.size() != scan.header.thermal_shot_count()) {
    throw std::runtime_error(path.string() + " holds " + std::to_string(scan.thermal_shots.size()) +
                             " thermal shots, expected " + std::to_string(scan.header.thermal_shot_count()));
  }
  return scan;
}

std::vector<std::filesystem::path> Spool::Pending() const {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
    if (entry.is_regular_file() && entry.path().extension() == kExtension) paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());  // names start with the zero-padded sequence
  return paths;
}

std::size_t UploadMessageCount(const SpooledScan& scan) {
  return std::max<std::size_t>(1, scan.chunks.size() + scan.thermal_shots.size());
}

v1::UploadScanRequest UploadMessage(const SpooledScan& scan, std::size_t index) {
  v1::UploadScanRequest request;
  if (index == 0) *request.mutable_header() = scan.header;
  if (index < scan.chunks.size()) {
    request.set_chunk_index(static_cast<std::uint32_t>(index));
    *request.mutable_chunk() = scan.chunks[index];
  } else if (index - scan.chunks.size() < scan.thermal_shots.size()) {
    const std::size_t shot = index - scan.chunks.size();
    request.set_shot_index(static_cast<std::uint32_t>(shot));
    *request.mutable_thermal_shot() = scan.thermal_shots[shot];
  }
  return request;
}

void Spool::Remove(const std::filesystem::path& path) const { std::filesystem::remove(path); }

void Spool::Reject(const std::filesystem::path& path) const {
  std::filesystem::create_directories(directory_ / "rejected");
  std::filesystem::rename(path, directory_ / "rejected" / path.filename());
}

}  // namespace vantage::agent
