#include "vantage/thermal_model/target_detection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include <absl/container/flat_hash_map.h>

#include <Eigen/Eigenvalues>

#include "vantage/geometry/settings_check.hpp"

namespace vantage::thermal_model {
namespace {

void Require(const std::optional<std::string>& error, const char* what) {
  if (error) throw std::invalid_argument(std::string(what) + ": " + *error);
}

std::uint64_t CellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t kOffset = std::int64_t{1} << 20;
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  return (static_cast<std::uint64_t>(x + kOffset) & kMask) << 42 |
         (static_cast<std::uint64_t>(y + kOffset) & kMask) << 21 | (static_cast<std::uint64_t>(z + kOffset) & kMask);
}

// Saturated points chained by gaps below cluster_gap_m, over a hash grid of that cell size.
std::vector<std::vector<std::size_t>> Clusters(const std::vector<Eigen::Vector3d>& points, double gap_m) {
  absl::flat_hash_map<std::uint64_t, std::vector<std::size_t>> cells;
  std::vector<Eigen::Vector3i> cell_of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d scaled = points[i] / gap_m;
    cell_of[i] = Eigen::Vector3i(static_cast<int>(std::floor(scaled.x())), static_cast<int>(std::floor(scaled.y())),
                                 static_cast<int>(std::floor(scaled.z())));
    cells[CellKey(cell_of[i].x(), cell_of[i].y(), cell_of[i].z())].push_back(i);
  }
  std::vector<bool> seen(points.size(), false);
  std::vector<std::vector<std::size_t>> clusters;
  const double gap_squared = gap_m * gap_m;
  for (std::size_t seed = 0; seed < points.size(); ++seed) {
    if (seen[seed]) continue;
    std::vector<std::size_t> cluster{seed};
    seen[seed] = true;
    for (std::size_t next = 0; next < cluster.size(); ++next) {
      const std::size_t i = cluster[next];
      const Eigen::Vector3i& c = cell_of[i];
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto found = cells.find(CellKey(c.x() + dx, c.y() + dy, c.z() + dz));
            if (found == cells.end()) continue;
            for (const std::size_t j : found->second) {
              if (seen[j] || (points[j] - points[i]).squaredNorm() > gap_squared) continue;
              seen[j] = true;
              cluster.push_back(j);
            }
          }
    }
    clusters.push_back(std::move(cluster));
  }
  return clusters;
}

float Median(std::vector<float> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The centroid of the disc's image in the nominal camera, from its scan points each weighted by the pixels it covers:
// (scanner solid angle per sample ∝ cos elevation) · (surface per scanner steradian: r_s² / cos incidence_s) ·
// (camera steradians per surface: cos incidence_c / r_c²) · (pixels per camera steradian: 1 / cos³ off-axis).
std::optional<Eigen::Vector2d> ImageCentroid(const ScanTarget& target, const Eigen::Matrix3d& head_from_scanner,
                                             const NominalCamera& nominal,
                                             const Eigen::Matrix<double, 3, 4>& projection) {
  const Eigen::Vector3d camera_centre = nominal.camera_in_head.translation();
  const Eigen::Vector3d axis = nominal.camera_in_head.linear().col(2);
  const Eigen::Vector3d normal = head_from_scanner * target.normal;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double total = 0;
  for (const Eigen::Vector3d& scanner_point : target.points_m) {
    const Eigen::Vector3d head = head_from_scanner * scanner_point;
    const Eigen::Vector3d image = projection * head.homogeneous();
    if (image.z() <= 0) return std::nullopt;
    const double range_s = scanner_point.norm();
    const Eigen::Vector3d to_camera = head - camera_centre;
    const double range_c = to_camera.norm();
    const double cos_elevation = scanner_point.head<2>().norm() / range_s;
    const double cos_incidence_s = std::max(std::abs(normal.dot(head)) / range_s, 0.05);
    const double cos_incidence_c = std::abs(normal.dot(to_camera)) / range_c;
    const double cos_off_axis = axis.dot(to_camera) / range_c;
    const double weight = cos_elevation * range_s * range_s / cos_incidence_s * cos_incidence_c / (range_c * range_c) /
                          (cos_off_axis * cos_off_axis * cos_off_axis);
    sum += weight * image.head<2>() / image.z();
    total += weight;
  }
  if (!(total > 0)) return std::nullopt;
  return sum / total;
}

// The image area in pixels of the disc in the nominal camera: its rim (radius from its points' spread in its plane,
// which for samples spread evenly over a disc is r²/2 on average) projected and measured as a polygon; nullopt when
// the rim is not all in front of the camera.
std::optional<double> ExpectedImageAreaPx(const ScanTarget& target, const Eigen::Matrix3d& head_from_scanner,
                                          const Eigen::Matrix<double, 3, 4>& projection) {
  if (target.points_m.empty()) return std::nullopt;
  double squared_sum = 0.0;
  for (const Eigen::Vector3d& point : target.points_m) {
    const Eigen::Vector3d offset = point - target.centre_m;
    squared_sum += (offset - offset.dot(target.normal) * target.normal).squaredNorm();
  }
  const double radius_m = std::sqrt(2.0 * squared_sum / static_cast<double>(target.points_m.size()));
  const Eigen::Vector3d normal = head_from_scanner * target.normal;
  const Eigen::Vector3d centre = head_from_scanner * target.centre_m;
  const Eigen::Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
  constexpr int kRimPoints = 32;
  std::vector<Eigen::Vector2d> rim;
  for (int i = 0; i < kRimPoints; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / kRimPoints;
    const Eigen::Vector3d image =
        projection * (centre + radius_m * (std::cos(angle) * e1 + std::sin(angle) * e2)).homogeneous();
    if (image.z() <= 0) return std::nullopt;
    rim.push_back(image.head<2>() / image.z());
  }
  double twice_area = 0.0;
  for (int i = 0; i < kRimPoints; ++i) {
    const Eigen::Vector2d& a = rim[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = rim[static_cast<std::size_t>((i + 1) % kRimPoints)];
    twice_area += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * std::abs(twice_area);
}

// Where the nominal camera's ray through `pixel` meets the disc's plane (head frame).
Eigen::Vector3d OnDisc(const Eigen::Vector2d& pixel, const Eigen::Vector3d& disc_point, const Eigen::Vector3d& normal,
                       const NominalCamera& nominal) {
  const Eigen::Vector3d optical((pixel.x() - nominal.cx_px) / nominal.fx_px,
                                (pixel.y() - nominal.cy_px) / nominal.fy_px, 1.0);
  const Eigen::Vector3d ray = nominal.camera_in_head.linear() * optical;
  const Eigen::Vector3d origin = nominal.camera_in_head.translation();
  const double along = normal.dot(ray);
  if (std::abs(along) < 1e-9) return disc_point;
  return origin + ray * (normal.dot(disc_point - origin) / along);
}

}  // namespace

std::optional<std::string> ScanTargetSettings::Validate() const {
  SettingsCheck check;
  check.Range("saturated_intensity", saturated_intensity, 0.0, 1.0, "")
      .Above("cluster_gap_m", cluster_gap_m, 0.0, 1.0, "m")
      .Count("min_points", static_cast<std::uint64_t>(std::max(min_points, 0)), 3, 1'000'000, "points")
      .Above("max_diameter_m", max_diameter_m, 0.0, 10.0, "m");
  return check.error();
}

std::optional<std::string> ColdBlobSettings::Validate() const {
  SettingsCheck check;
  check.Above("min_contrast_k", min_contrast_k, 0.0, 1000.0, "K")
      .Count("min_pixels", static_cast<std::uint64_t>(std::max(min_pixels, 0)), 1, 1'000'000, "pixels")
      .Count("max_pixels", static_cast<std::uint64_t>(std::max(max_pixels, 0)), 1, 100'000'000, "pixels")
      .Require(max_pixels >= min_pixels, "max_pixels must be at least min_pixels")
      .Count("border_px", static_cast<std::uint64_t>(std::max(border_px, 0)), 0, 1000, "px");
  return check.error();
}

std::optional<std::string> TargetMatchSettings::Validate() const {
  SettingsCheck check;
  check.Above("max_distance_px", max_distance_px, 0.0, 10000.0, "px")
      .Range("max_area_ratio", max_area_ratio, 1.0, 1000.0, "");
  return check.error();
}

std::vector<ScanTarget> DetectScanTargets(const PointCloud& scan, const ScanTargetSettings& settings) {
  Require(settings.Validate(), "scan target settings");
  if (scan.intensities.size() != scan.points.size())
    throw std::invalid_argument("scan targets: the scan needs one intensity per point");
  std::vector<Eigen::Vector3d> saturated;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (scan.intensities[i] >= settings.saturated_intensity) saturated.push_back(scan.points[i]);
  }
  std::vector<ScanTarget> targets;
  for (const std::vector<std::size_t>& cluster : Clusters(saturated, settings.cluster_gap_m)) {
    if (static_cast<int>(cluster.size()) < settings.min_points) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const std::size_t i : cluster) mean += saturated[i];
    mean /= static_cast<double>(cluster.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    double diameter_squared = 0.0;
    for (const std::size_t i : cluster) {
      const Eigen::Vector3d d = saturated[i] - mean;
      scatter += d * d.transpose();
      diameter_squared = std::max(diameter_squared, 4.0 * d.squaredNorm());
    }
    if (diameter_squared > settings.max_diameter_m * settings.max_diameter_m) continue;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
    ScanTarget target;
    target.normal = solver.eigenvectors().col(0);
    if (target.normal.dot(mean) > 0) target.normal = -target.normal;  // towards the scanner
    target.centre_m = mean;
    for (const std::size_t i : cluster) target.points_m.push_back(saturated[i]);
    targets.push_back(target);
  }
  return targets;
}

std::vector<ColdBlob> DetectColdBlobs(const ThermalShot& shot, const ColdBlobSettings& settings) {
  Require(settings.Validate(), "cold blob settings");
  const int width = shot.width_px, height = shot.height_px;
  if (width <= 0 || height <= 0 || shot.kelvin.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("cold blobs: the shot's pixels do not match its size");
  const float background = Median(shot.kelvin);
  const float threshold = background - static_cast<float>(settings.min_contrast_k);
  std::vector<int> label(shot.kelvin.size(), 0);  // 0 unvisited, 1 visited
  std::vector<ColdBlob> blobs;
  std::vector<int> stack;
  for (std::size_t start = 0; start < shot.kelvin.size(); ++start) {
    if (label[start] != 0 || shot.kelvin[start] > threshold) continue;
    label[start] = 1;
    stack.assign(1, static_cast<int>(start));
    double sum_u = 0, sum_v = 0, sum_k = 0;
    int count = 0;
    bool touches_border = false;
    while (!stack.empty()) {
      const int pixel = stack.back();
      stack.pop_back();
      const int u = pixel % width, v = pixel / width;
      sum_u += u + 0.5;
      sum_v += v + 0.5;
      sum_k += shot.kelvin[static_cast<std::size_t>(pixel)];
      ++count;
      if (u < settings.border_px || v < settings.border_px || u >= width - settings.border_px ||
          v >= height - settings.border_px)
        touches_border = true;
      const int neighbours[4][2] = {{u - 1, v}, {u + 1, v}, {u, v - 1}, {u, v + 1}};
      for (const auto& [nu, nv] : neighbours) {
        if (nu < 0 || nv < 0 || nu >= width || nv >= height) continue;
        const auto index =
            static_cast<std::size_t>(nv) * static_cast<std::size_t>(width) + static_cast<std::size_t>(nu);
        if (label[index] != 0 || shot.kelvin[index] > threshold) continue;
        label[index] = 1;
        stack.push_back(static_cast<int>(index));
      }
    }
    if (touches_border || count < settings.min_pixels || count > settings.max_pixels) continue;
    ColdBlob blob;
    blob.centre_px = Eigen::Vector2d(sum_u / count, sum_v / count);
    blob.pixels = count;
    blob.contrast_k = background - sum_k / count;
    blobs.push_back(blob);
  }
  return blobs;
}

Eigen::Matrix<double, 3, 4> NominalCamera::Projection() const {
  Eigen::Matrix3d intrinsics;
  intrinsics << fx_px, 0, cx_px, 0, fy_px, cy_px, 0, 0, 1;
  const Eigen::Isometry3d camera_from_head = camera_in_head.inverse();
  Eigen::Matrix<double, 3, 4> extrinsics;
  extrinsics << camera_from_head.linear(), camera_from_head.translation();
  return intrinsics * extrinsics;
}

std::vector<Correspondence> MatchTargets(const std::vector<ScanTarget>& targets, const std::vector<ColdBlob>& blobs,
                                         const ThermalShot& shot, const NominalCamera& nominal,
                                         const TargetMatchSettings& settings) {
  Require(settings.Validate(), "target match settings");
  const Eigen::Matrix<double, 3, 4> projection = nominal.Projection();
  const Eigen::Matrix3d head_from_scanner = HeadFromScanner(shot.pan_deg, shot.tilt_deg);
  std::vector<Eigen::Vector3d> heads(targets.size());
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // distance, target, blob
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::optional<Eigen::Vector2d> centroid = ImageCentroid(targets[t], head_from_scanner, nominal, projection);
    if (!centroid) continue;
    const std::optional<double> area_px = ExpectedImageAreaPx(targets[t], head_from_scanner, projection);
    if (!area_px || !(*area_px > 0)) continue;
    const Eigen::Vector2d& pixel = *centroid;
    heads[t] = OnDisc(pixel, head_from_scanner * targets[t].centre_m, head_from_scanner * targets[t].normal, nominal);
    for (std::size_t b = 0; b < blobs.size(); ++b) {
      const double distance = (blobs[b].centre_px - pixel).norm();
      const double ratio = blobs[b].pixels / *area_px;
      if (distance > settings.max_distance_px || ratio > settings.max_area_ratio ||
          ratio < 1.0 / settings.max_area_ratio)
        continue;
      pairs.emplace_back(distance, t, b);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> target_used(targets.size(), false), blob_used(blobs.size(), false);
  std::vector<Correspondence> correspondences;
  for (const auto& [distance, t, b] : pairs) {
    if (target_used[t] || blob_used[b]) continue;
    target_used[t] = blob_used[b] = true;
    correspondences.push_back({heads[t], blobs[b].centre_px});
  }
  return correspondences;
}

}  // namespace vantage::thermal_model
