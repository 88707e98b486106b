#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "vantage/geometry/point_cloud.hpp"
#include "vantage/thermal_model/thermal_shot.hpp"

namespace vantage::thermal_model {

// MoPATD's calibration targets (58.3.1): cold bodies carrying retro-reflective discs, saturated in the scanner's
// reflectance and cold in the thermal image. This file finds them in both and pairs them up.

struct ScanTargetSettings {
  float saturated_intensity = 0.999f;  // plaster returns at most ~0.8; retro-reflective sheeting clips at 1
  double cluster_gap_m = 0.03;         // saturated points closer than this belong to one disc
  int min_points = 12;
  double max_diameter_m = 0.5;  // a larger saturated cluster is a mirror or a sign, not a target

  std::optional<std::string> Validate() const;
};

// A disc found in a scan, in the scanner frame: its points, their mean and its fitted plane's normal (facing the
// scanner). MatchTargets turns the points into the point a camera sees as the blob's centroid.
struct ScanTarget {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  std::vector<Eigen::Vector3d> points_m;
};

std::vector<ScanTarget> DetectScanTargets(const PointCloud& scan, const ScanTargetSettings& settings = {});

struct ColdBlobSettings {
  // A pixel belongs to a blob when it is this much below the image's robust background (the median): an ice-cold
  // target is ~20 K below a room, a thermal bridge a few kelvin.
  double min_contrast_k = 10.0;
  int min_pixels = 6;
  int max_pixels = 20000;
  int border_px = 2;  // blobs touching the image border are cut and dropped

  std::optional<std::string> Validate() const;
};

// A cold blob of a thermal shot: its sub-pixel centroid (pixel-centre convention of ThermalShot: pixel (u, v) covers
// [u, u+1) × [v, v+1)), its size and how far below the background it is.
struct ColdBlob {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  int pixels = 0;
  double contrast_k = 0.0;
};

std::vector<ColdBlob> DetectColdBlobs(const ThermalShot& shot, const ColdBlobSettings& settings = {});

// What a user must give before the first calibration: the camera's data-sheet pinhole (focal lengths and principal
// point in pixels, e.g. from the fields of view over the sensor) and the mount as designed (the camera's optical frame,
// x right, y down, z the view, in the head frame at pan 0, tilt 0) to within a few degrees and centimetres. It only
// pairs targets with blobs; the calibration then finds the true M.
struct NominalCamera {
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  Eigen::Isometry3d camera_in_head = Eigen::Isometry3d::Identity();

  Eigen::Matrix<double, 3, 4> Projection() const;
};

struct TargetMatchSettings {
  double max_distance_px = 25.0;  // a target's nominal projection must fall this close to its blob
  // A blob's pixel count must be within this factor of the area the disc covers in the nominal camera (its radius
  // and plane from its scan points, through the intrinsics at its distance): a factor of two absorbs the pixelisation
  // of a disc a few pixels across, while a cold region of the room or a disc partly hidden from the camera (whose
  // centre the scan and the camera then see apart) differs more.
  double max_area_ratio = 2.0;

  std::optional<std::string> Validate() const;
};

// One scanner point ↔ thermal pixel pair of Eq. 58.2, the point already in the head frame at pan 0, tilt 0
// (HeadFromScanner of the shot it was seen in), so pairs from several shots combine.
struct Correspondence {
  Eigen::Vector3d head_m = Eigen::Vector3d::Zero();
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();
};

// Pairs each scan target with the nearest blob of the shot around its nominal projection whose size fits the disc's,
// one to one (closest pairs first), within max_distance_px. A disc's image centroid is not the image of its centre
// (perspective): the target's point is where the nominal camera's ray through the centroid of its points' projections
// meets the disc's plane, each point weighted by the image area it stands for (the scanner samples evenly in azimuth
// and elevation, pixels evenly on the image plane), so both sides measure the same spot to within the camera's small
// offset and mounting error.
std::vector<Correspondence> MatchTargets(const std::vector<ScanTarget>& targets, const std::vector<ColdBlob>& blobs,
                                         const ThermalShot& shot, const NominalCamera& nominal,
                                         const TargetMatchSettings& settings = {});

}  // namespace vantage::thermal_model
