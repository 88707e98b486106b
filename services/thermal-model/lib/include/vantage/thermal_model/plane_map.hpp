#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/thermal_model/plane.hpp"
#include "vantage/thermal_model/plane_map_settings.hpp"

namespace vantage::thermal_model {

// The map's scans, voxels, regions and planes (plane_map_state.hpp, private to the library).
struct PlaneMapState;

// What one update did and cost.
struct PlaneUpdateStats {
  double time_s = 0.0;
  std::size_t planes = 0;          // planes in the map after the update
  std::size_t planes_changed = 0;  // planes re-extracted (new, grown, moved or removed)
  std::size_t voxels = 0;          // voxels of the map after the filter
  // Where time_s went (wall clock), for the bench: the voxel filter and sums; centroids, outliers and normals;
  // region growing; RANSAC, refit and support; merging; outlines (projection, hull, Douglas–Peucker); labels.
  double filter_s = 0.0;
  double normals_s = 0.0;
  double growing_s = 0.0;
  double fitting_s = 0.0;
  double merging_s = 0.0;
  double outline_s = 0.0;
  double labels_s = 0.0;
};

// A mission's parametric expression map (wall-climbing paper III.B), kept incrementally: each registered scan is
// voxel-filtered into the map and only the planes its voxels touch are re-extracted. The planes are a function of
// the scans and their current poses, not of the order updates came in (up to floating-point rounding), so a restarted
// service that is re-sent the scans ends with the planes of an uninterrupted one.
class PlaneMap {
 public:
  explicit PlaneMap(PlaneMapSettings settings = {});
  ~PlaneMap();
  PlaneMap(PlaneMap&&) noexcept;
  PlaneMap& operator=(PlaneMap&&) noexcept;

  // Adds a scan (points in the scanner frame, pose in the mission frame); a scan id already in the map is moved to
  // `pose` and its points replaced.
  PlaneUpdateStats AddScan(const std::string& scan_id, const Eigen::Isometry3d& pose, const PointCloud& scanner_points);
  // Moves scans already in the map to new poses (the pose graph refined them); ids not in the map are returned in
  // `missing` and change nothing. Scans that moved less than settings.pose_follow_* are left where they are.
  PlaneUpdateStats UpdatePoses(const std::vector<std::pair<std::string, Eigen::Isometry3d>>& poses,
                               std::vector<std::string>* missing = nullptr);

  bool HasScan(const std::string& scan_id) const;
  std::vector<std::string> ScanIds() const;  // in the order they were added
  const std::vector<Plane>& Planes() const;
  const PlaneMapSettings& settings() const;

 private:
  std::unique_ptr<PlaneMapState> state_;
};

}  // namespace vantage::thermal_model
