#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/geometry/scanner_defaults.hpp"
#include "vantage/registration/combined_map.hpp"
#include "vantage/registration/icp.hpp"
#include "vantage/registration/ndt.hpp"
#include "vantage/registration/normalize_pose.hpp"
#include "vantage/registration/preprocess.hpp"
#include "vantage/registration/quality_gate.hpp"

namespace vantage::registration {

// How a scan is aligned to the map: BIMBot's coarse-to-fine ICP, or (wall-climbing paper, lidar-degraded spaces) NDT
// from an IMU-integrated guess, finished by the fine ICP stages so the pose and the quality gate meet the same
// millimetre standard as ICP's.
enum class RegistrationMethod { kIcp, kNdt };

struct RegistrationSettings {
  PreprocessSettings preprocess;
  NormalizePoseSettings normalize;
  RegistrationMethod method = RegistrationMethod::kIcp;
  IcpSettings icp;
  NdtSettings ndt;
  // After NDT: the paper's last three radii only; NDT has already found the basin.
  IcpSettings ndt_refinement{
      .stages = {{.radius_m = 0.05, .max_iterations = 40, .source_voxel_m = 0.05},
                 {.radius_m = 0.02, .max_iterations = 40, .source_voxel_m = 0.05},
                 {.radius_m = 0.01, .max_iterations = 30, .source_voxel_m = 0.05}},
      .capture_stages = {},
  };
  QualityGateSettings gate;
  double crop_radius_m = 20.0;  // map volume around the robot; scan points beyond it are not matched either

  // Empty when every field is within its range; else the first field that is not (with its value, range and unit).
  std::optional<std::string> Validate() const;
};

struct ScanToRegister {
  const PointCloud& points;  // scanner frame, raw
  bool first_scan = false;
  Eigen::Isometry3d prior = Eigen::Isometry3d::Identity();  // mission frame; ignored for the first scan
  // > 0: the mast height as given (an override): the first scan's floor is searched around it, and a later scan's
  // prior is lifted to it when it is off by more than ICP's first radius. 0: the floor is found from the data.
  double scanner_height_m = 0.0;
};

// Where the time of one registration went, for logs and benchmarks.
struct RegistrationTimings {
  double preprocess_s = 0.0;
  double normalize_s = 0.0;
  double crop_s = 0.0;
  double kdtree_s = 0.0;
  double icp_s = 0.0;  // the alignment: ICP, or NDT and its ICP refinement
  double quality_s = 0.0;
};

struct RegistrationResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // scanner pose in the mission frame
  RegistrationQuality quality;
  RegistrationTimings timings;
  PointCloud preprocessed;  // scanner frame: what the combined map takes once the caller commits the scan
};

// BIMBot 3.2.3–3.2.4 and Algorithm 1 for one scan; `map_scan_ids` names the map scans to register against (all
// when empty). Never throws for bad geometry: a scan that cannot be registered comes back with `passed == false`.
RegistrationResult RegisterScan(const ScanToRegister& scan, const CombinedMap& map,
                                const std::vector<std::string>& map_scan_ids,
                                const RegistrationSettings& settings = {});

}  // namespace vantage::registration
