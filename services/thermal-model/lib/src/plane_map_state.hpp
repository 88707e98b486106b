#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <absl/container/flat_hash_map.h>
#include <Eigen/Geometry>

#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/plane_map.hpp"
#include "vantage/thermal_model/plane_map_settings.hpp"
#include "vantage/thermal_model/plane_merging.hpp"
#include "vantage/thermal_model/voxel_map.hpp"
#include "vantage/thermal_model/voxel_neighbourhoods.hpp"

namespace vantage::thermal_model {

// One scan as the map keeps it: its voxel-filtered points in its scanner frame, and the pose they are in the map at.
struct MapScan {
  std::vector<Eigen::Vector3f> points;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// One merge group and the planes extracted from it (one per connected patch).
struct PlaneGroup {
  std::vector<std::uint64_t> regions;  // region ids, ascending
  std::vector<std::uint64_t> inliers;  // the regions' inlier voxels, ascending (to carry plane ids over)
  std::vector<Plane> planes;           // ids set
};

struct PlaneMapState {
  explicit PlaneMapState(PlaneMapSettings s) : settings(s), voxels(s.voxel_size_m) {}

  PlaneMapSettings settings;
  VoxelMap voxels;
  std::vector<std::string> order;
  absl::flat_hash_map<std::string, MapScan> scans;
  std::map<std::uint64_t, PlaneRegion> regions;  // by id
  std::vector<PlaneGroup> groups;
  std::vector<Plane> planes;  // every group's planes, labelled, by id
  std::uint32_t next_id = 1;
  std::uint32_t growth_pass = 0;
  VoxelNeighbourhoods neighbourhoods;  // scratch of the update, kept for its buffers
};

// Re-segments what the changed voxels can have changed (plane_map_update.cpp) and returns what it did.
PlaneUpdateStats UpdateSegmentation(PlaneMapState& state, std::vector<std::uint64_t> changed);

}  // namespace vantage::thermal_model
