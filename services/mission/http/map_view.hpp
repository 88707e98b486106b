#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mission/store/store.hpp"

namespace vantage::mission::http {

struct MapViewSettings {
  double default_voxel_m = 0.05;  // the dashboard's view, not the export's 1 cm
  double min_voxel_m = 0.01;
  std::uint32_t default_max_points = 100000;  // what a software renderer draws smoothly (DESIGN §8)
  std::uint32_t max_points_limit = 2000000;
  std::size_t cached_maps = 4;
};

// The combined map at one voxel size, as the browser draws it: float32 mission-frame coordinates.
struct MapSnapshot {
  std::vector<float> xyz;        // 3 per point
  std::vector<float> intensity;  // empty, or one per point
  std::uint32_t scans = 0;
  double voxel_m = 0.0;
  std::size_t size() const { return xyz.size() / 3; }
};

// The map's wire format, little-endian: a 32-byte head ("VPC1", u32 points in this body, u32 flags (bit 0:
// intensities follow), u32 points of the whole map, u32 scans, f32 voxel_m, 8 bytes zero), then f32 x y z per
// point, then (flag 0) f32 intensity per point. At most `max_points`, taken at an even stride over the map.
std::string EncodeMap(const MapSnapshot& snapshot, std::uint32_t max_points);

// Builds the combined map (CombinedCloud, as the export does) at the view's voxel size and keeps the last few: a
// map is rebuilt only when the mission's registered scans or their poses changed since.
class MapView {
 public:
  MapView(Store& store, MapViewSettings settings = {});
  std::shared_ptr<const MapSnapshot> Snapshot(const std::string& mission_id, double voxel_m);
  const MapViewSettings& settings() const { return settings_; }

 private:
  struct Entry {
    std::string mission_id;
    double voxel_m;
    std::string scans_signature;
    std::shared_ptr<const MapSnapshot> snapshot;
  };
  Store& store_;
  MapViewSettings settings_;
  std::mutex mutex_;          // one build at a time: two cores, and concurrent viewers want the same map
  std::list<Entry> entries_;  // most recently used first
};

}  // namespace vantage::mission::http
