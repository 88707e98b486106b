#include "mission/http/map_view.hpp"

#include <bit>
#include <cstring>

#include <spdlog/spdlog.h>

#include "mission/lib/combined_cloud.hpp"
#include "mission/store/proto_json.hpp"

namespace vantage::mission::http {
namespace {

static_assert(std::endian::native == std::endian::little, "the map's wire format is written as host floats");

template <typename T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// What the map depends on: which scans are merged, and where.
std::string SignatureOf(const std::vector<RegisteredScan>& scans) {
  std::string signature;
  for (const RegisteredScan& scan : scans) signature += scan.scan_id + ToJson(scan.estimated_pose) + ";";
  return signature;
}

}  // namespace

std::string EncodeMap(const MapSnapshot& snapshot, std::uint32_t max_points) {
  const std::size_t total = snapshot.size();
  const std::size_t count = std::min<std::size_t>(total, max_points);
  const bool with_intensity = !snapshot.intensity.empty();
  std::string out;
  out.reserve(32 + count * (with_intensity ? 16 : 12));
  out.append("VPC1", 4);
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(count));
  Put<std::uint32_t>(out, with_intensity ? 1u : 0u);
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(total));
  Put<std::uint32_t>(out, snapshot.scans);
  Put<float>(out, static_cast<float>(snapshot.voxel_m));
  Put<std::uint64_t>(out, 0);
  // An even stride keeps the density even: the map is already one point per voxel.
  const auto source = [&](std::size_t k) { return k * total / count; };
  for (std::size_t k = 0; k < count; ++k) out.append(reinterpret_cast<const char*>(&snapshot.xyz[3 * source(k)]), 12);
  if (with_intensity) {
    for (std::size_t k = 0; k < count; ++k) Put<float>(out, snapshot.intensity[source(k)]);
  }
  return out;
}

MapView::MapView(Store& store, MapViewSettings settings) : store_(store), settings_(settings) {}

std::shared_ptr<const MapSnapshot> MapView::Snapshot(const std::string& mission_id, double voxel_m) {
  std::vector<RegisteredScan> scans = store_.RegisteredScans(mission_id);
  const std::string signature = SignatureOf(scans);
  std::lock_guard lock(mutex_);
  for (auto entry = entries_.begin(); entry != entries_.end(); ++entry) {
    if (entry->mission_id != mission_id || entry->voxel_m != voxel_m) continue;
    if (entry->scans_signature == signature) {
      entries_.splice(entries_.begin(), entries_, entry);
      return entries_.front().snapshot;
    }
    entries_.erase(entry);
    break;
  }
  auto snapshot = std::make_shared<MapSnapshot>();
  snapshot->scans = static_cast<std::uint32_t>(scans.size());
  snapshot->voxel_m = voxel_m;
  CombinedCloud combined(store_, std::move(scans), voxel_m);
  PointCloud part;
  while (combined.Next(part)) {
    for (const Eigen::Vector3d& point : part.points) {
      snapshot->xyz.insert(snapshot->xyz.end(), {static_cast<float>(point.x()), static_cast<float>(point.y()),
                                                 static_cast<float>(point.z())});
    }
    snapshot->intensity.insert(snapshot->intensity.end(), part.intensities.begin(), part.intensities.end());
  }
  spdlog::info("event=map_view_built mission={} scans={} voxel_m={} points={}", mission_id, snapshot->scans, voxel_m,
               snapshot->size());
  entries_.push_front(Entry{mission_id, voxel_m, signature, snapshot});
  while (entries_.size() > settings_.cached_maps) entries_.pop_back();
  return snapshot;
}

}  // namespace vantage::mission::http
