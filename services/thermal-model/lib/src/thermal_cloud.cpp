#include "vantage/thermal_model/thermal_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "thermal_cloud_normals.hpp"
#include "thermal_cloud_zbuffer.hpp"
#include "vantage/geometry/settings_check.hpp"

namespace vantage::thermal_model {
namespace {

constexpr double kCelsiusOffset = 273.15;

// One shot's reading of a point: the mean of the pixels around its projection that see the point's own surface (the
// z-buffer there agrees with its depth), vignetting corrected; NaN where the camera does not see it.
struct Reading {
  double kelvin = std::numeric_limits<double>::quiet_NaN();
  double depth_m = 0.0;
};

class ShotReader {
 public:
  ShotReader(const ThermalShot& shot, const CameraCalibration& calibration, const ShotCamera& camera,
             const DepthBuffer& depth, const ThermalCloudSettings& settings)
      : shot_(shot),
        calibration_(calibration),
        camera_(camera),
        depth_(depth),
        settings_(settings),
        step_rad_(settings.scan_step_deg * std::numbers::pi / 180.0) {}

  Reading Read(const Eigen::Vector3d& point) const {
    Reading reading;
    const Eigen::Vector3d image = camera_.scanner_projection * point.homogeneous();
    const double depth = image.z();
    if (depth < settings_.min_depth_m || depth > settings_.max_depth_m) return reading;
    const double u = image.x() / depth, v = image.y() / depth;
    const int border = settings_.image_border_px;
    if (!(u >= border && v >= border && u < shot_.width_px - border && v < shot_.height_px - border)) return reading;
    const int pu = static_cast<int>(u), pv = static_cast<int>(v);
    const double margin = settings_.occlusion_margin_m + settings_.occlusion_margin_fraction * depth;
    const double nearest = depth_.At(pu, pv);
    if (depth > nearest + margin) return reading;  // something nearer the camera covers the point
    // The z-buffer's splats reach past a foreground surface's true edge by up to their radius, so there the buffer
    // says "foreground" over pixels that see the background: a depth edge within that radius (plus the 3 × 3 read)
    // means the pixels around the point may mix two surfaces.
    if (settings_.skip_depth_edges) {
      const double splat_px = std::clamp(settings_.splat_scale * camera_.focal_px * step_rad_ * point.norm() / depth,
                                         0.5, static_cast<double>(settings_.max_splat_radius_px));
      const int reach = static_cast<int>(std::ceil(splat_px)) + 1;
      for (int dv = -reach; dv <= reach; ++dv) {
        for (int du = -reach; du <= reach; ++du) {
          const int nu = pu + du, nv = pv + dv;
          if (nu < 0 || nv < 0 || nu >= shot_.width_px || nv >= shot_.height_px) return reading;
          if (std::abs(depth_.At(nu, nv) - depth) > margin) return reading;
        }
      }
    }
    double sum = 0;
    int count = 0;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int nu = pu + du, nv = pv + dv;
        if (nu < 0 || nv < 0 || nu >= shot_.width_px || nv >= shot_.height_px) continue;
        if (std::abs(depth_.At(nu, nv) - depth) > margin) continue;  // only without skip_depth_edges
        double kelvin = shot_.At(nu, nv);
        if (settings_.correct_vignetting) kelvin += calibration_.vignetting.LossK(nu + 0.5, nv + 0.5);
        sum += kelvin;
        ++count;
      }
    }
    if (count == 0) return reading;
    reading.kelvin = sum / count;
    reading.depth_m = depth;
    return reading;
  }

  const ShotCamera& camera() const { return camera_; }

 private:
  const ThermalShot& shot_;
  const CameraCalibration& calibration_;
  const ShotCamera& camera_;
  const DepthBuffer& depth_;
  const ThermalCloudSettings& settings_;
  double step_rad_;
};

}  // namespace

std::optional<std::string> ThermalCloudSettings::Validate() const {
  SettingsCheck check;
  check.Above("scan_step_deg", scan_step_deg, 0.0, 10.0, "deg")
      .Above("splat_scale", splat_scale, 0.0, 10.0, "")
      .Count("max_splat_radius_px", static_cast<std::uint64_t>(std::max(max_splat_radius_px, 0)), 1, 64, "px")
      .Range("occlusion_margin_m", occlusion_margin_m, 0.0, 10.0, "m")
      .Range("occlusion_margin_fraction", occlusion_margin_fraction, 0.0, 1.0, "")
      .Above("min_depth_m", min_depth_m, 0.0, 100.0, "m")
      .Above("max_depth_m", max_depth_m, 0.0, 10000.0, "m")
      .Require(max_depth_m > min_depth_m, "max_depth_m must exceed min_depth_m")
      .Above("max_viewing_angle_deg", max_viewing_angle_deg, 0.0, 90.0, "deg")
      .Count("image_border_px", static_cast<std::uint64_t>(std::max(image_border_px, 0)), 0, 1000, "px")
      .Above("normal_voxel_m", normal_voxel_m, 0.0, 10.0, "m")
      .Above("reference_distance_m", reference_distance_m, 0.0, 10000.0, "m");
  return check.error();
}

PointTemperatures TemperaturesOfScan(const std::vector<Eigen::Vector3d>& points_scanner,
                                     const std::vector<ThermalShot>& shots, const CameraCalibration& calibration,
                                     const ThermalCloudSettings& settings,
                                     const std::vector<Eigen::Vector3f>& normals) {
  if (const auto error = settings.Validate()) throw std::invalid_argument("thermal cloud settings: " + *error);
  if (!normals.empty() && normals.size() != points_scanner.size())
    throw std::invalid_argument("thermal cloud: give one normal per point or none");
  for (const ThermalShot& shot : shots) {
    if (shot.width_px != calibration.width_px || shot.height_px != calibration.height_px ||
        shot.kelvin.size() != static_cast<std::size_t>(shot.width_px) * static_cast<std::size_t>(shot.height_px))
      throw std::invalid_argument("thermal cloud: a shot's image size differs from the calibration's");
  }
  const std::vector<Eigen::Vector3f> estimated = normals.empty() && !shots.empty()
                                                     ? CoarseNormals(points_scanner, settings.normal_voxel_m)
                                                     : std::vector<Eigen::Vector3f>{};
  const std::vector<Eigen::Vector3f>& point_normals = normals.empty() ? estimated : normals;

  std::vector<ShotCamera> cameras;
  for (const ThermalShot& shot : shots) cameras.push_back(MakeShotCamera(calibration, shot));
  std::vector<std::unique_ptr<DepthBuffer>> depths(shots.size());
  tbb::parallel_for(std::size_t{0}, shots.size(), [&](std::size_t s) {
    depths[s] = std::make_unique<DepthBuffer>(cameras[s], points_scanner, settings);
  });
  std::vector<ShotReader> readers;
  for (std::size_t s = 0; s < shots.size(); ++s)
    readers.emplace_back(shots[s], calibration, cameras[s], *depths[s], settings);

  PointTemperatures result;
  result.celsius.assign(points_scanner.size(), std::numeric_limits<float>::quiet_NaN());
  result.weight.assign(points_scanner.size(), 0.0f);
  const double min_cos = std::cos(settings.max_viewing_angle_deg * std::numbers::pi / 180.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points_scanner.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        const Eigen::Vector3d& point = points_scanner[i];
                        const Eigen::Vector3d normal = point_normals[i].cast<double>();
                        double sum_weight = 0, sum = 0;
                        for (const ShotReader& reader : readers) {
                          const Reading reading = reader.Read(point);
                          if (std::isnan(reading.kelvin)) continue;
                          // A normal-less point (an edge, a cube too sparse) is weighed as seen face on.
                          const Eigen::Vector3d ray = (point - reader.camera().centre_scanner_m).normalized();
                          const double cos_view = normal.isZero() ? 1.0 : std::abs(normal.dot(ray));
                          if (cos_view < min_cos) continue;
                          const double distance = reading.depth_m / settings.reference_distance_m;
                          const double weight = cos_view / (1.0 + distance * distance);
                          sum_weight += weight;
                          sum += weight * reading.kelvin;
                        }
                        if (sum_weight <= 0) continue;
                        result.celsius[i] = static_cast<float>(sum / sum_weight - kCelsiusOffset);
                        result.weight[i] = static_cast<float>(sum_weight);
                      }
                    });
  result.with_temperature = static_cast<std::size_t>(
      std::count_if(result.celsius.begin(), result.celsius.end(), [](float c) { return !std::isnan(c); }));
  return result;
}

}  // namespace vantage::thermal_model
