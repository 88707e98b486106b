#include "vantage/thermal_model/plane_labels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "vantage/geometry/angles.hpp"

namespace vantage::thermal_model {
namespace {

constexpr double kLevelToleranceM = 0.15;
constexpr double kTiltDeg = 10.0;
constexpr double kLevelAreaShare = 0.25;  // of the largest level of the same kind
constexpr double kMinLevelAreaM2 = 1.0;
constexpr double kMinWallAreaM2 = 0.5;
// A column's or a pilaster's face (0.3–0.6 m in the worlds and in most buildings) is not a wall.
constexpr double kMinWallWidthM = 1.0;

double Clamp01(double value) { return std::clamp(value, 0.0, 1.0); }

// 0.5 when `margin` is zero (the rule just holds), 1 when it is `full` or more.
double Sure(double margin, double full) { return 0.5 + 0.5 * Clamp01(margin / full); }

struct Level {
  double z_m;
  double area_m2;
};

// Up- or down-facing horizontal planes grouped into levels by height, lowest first.
std::vector<Level> Levels(const std::vector<Plane>& planes, double facing) {
  const double min_cos = std::cos(Radians(kTiltDeg));
  std::vector<std::pair<double, double>> heights;  // (z, area)
  for (const Plane& plane : planes) {
    if (facing * plane.normal.z() >= min_cos) heights.emplace_back(plane.centroid.z(), plane.area_m2);
  }
  std::sort(heights.begin(), heights.end());
  std::vector<Level> levels;
  double weighted = 0.0;
  for (const auto& [z, area] : heights) {
    if (levels.empty() || z - levels.back().z_m > kLevelToleranceM) {
      levels.push_back({z, 0.0});
      weighted = 0.0;
    }
    Level& level = levels.back();
    weighted += z * area;
    level.area_m2 += area;
    level.z_m = weighted / level.area_m2;
  }
  return levels;
}

std::optional<double> PickLevel(const std::vector<Level>& levels, bool lowest) {
  double largest = 0.0;
  for (const Level& level : levels) largest = std::max(largest, level.area_m2);
  const double needed = std::max(kMinLevelAreaM2, kLevelAreaShare * largest);
  std::optional<double> picked;
  for (const Level& level : levels) {
    if (level.area_m2 < needed) continue;
    if (!picked || (lowest ? level.z_m < *picked : level.z_m > *picked)) picked = level.z_m;
  }
  return picked;
}

}  // namespace

BuildingLevels FindLevels(const std::vector<Plane>& planes) {
  BuildingLevels levels;
  levels.floor_z_m = PickLevel(Levels(planes, 1.0), true);
  levels.ceiling_z_m = PickLevel(Levels(planes, -1.0), false);
  return levels;
}

void LabelPlanes(std::vector<Plane>& planes) {
  const BuildingLevels levels = FindLevels(planes);
  // Without a floor or a ceiling in the map yet, the vertical planes' own extent stands in for them.
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -std::numeric_limits<double>::infinity();
  for (const Plane& plane : planes) {
    for (const Eigen::Vector3d& vertex : plane.vertices) {
      lowest = std::min(lowest, vertex.z());
      highest = std::max(highest, vertex.z());
    }
  }
  const double floor_z = levels.floor_z_m.value_or(lowest);
  const double ceiling_z = levels.ceiling_z_m.value_or(highest);
  const double height_m = std::max(ceiling_z - floor_z, 0.5);
  const double horizontal_cos = std::cos(Radians(kTiltDeg));
  const double vertical_sin = std::sin(Radians(kTiltDeg));

  for (Plane& plane : planes) {
    const double nz = plane.normal.z();
    const double tilt_margin_horizontal = (std::abs(nz) - horizontal_cos) / (1.0 - horizontal_cos);
    plane.label = PlaneLabel::kOther;
    plane.confidence = 0.5;
    if (nz >= horizontal_cos && levels.floor_z_m) {
      const double off = std::abs(plane.centroid.z() - *levels.floor_z_m);
      if (off <= kLevelToleranceM) {
        plane.label = PlaneLabel::kFloor;
        plane.confidence =
            std::min(Sure(tilt_margin_horizontal, 0.5), Sure(kLevelToleranceM - off, kLevelToleranceM / 2));
        continue;
      }
    }
    if (-nz >= horizontal_cos && levels.ceiling_z_m) {
      const double off = std::abs(plane.centroid.z() - *levels.ceiling_z_m);
      if (off <= kLevelToleranceM) {
        plane.label = PlaneLabel::kCeiling;
        plane.confidence =
            std::min(Sure(tilt_margin_horizontal, 0.5), Sure(kLevelToleranceM - off, kLevelToleranceM / 2));
        continue;
      }
    }
    if (std::abs(nz) <= vertical_sin && !plane.vertices.empty()) {
      double bottom = std::numeric_limits<double>::infinity();
      double top = -std::numeric_limits<double>::infinity();
      const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(plane.normal).normalized();
      double left = std::numeric_limits<double>::infinity();
      double right = -std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& vertex : plane.vertices) {
        bottom = std::min(bottom, vertex.z());
        top = std::max(top, vertex.z());
        left = std::min(left, along.dot(vertex));
        right = std::max(right, along.dot(vertex));
      }
      const double width_margin = (right - left) - kMinWallWidthM;
      const double rise_margin = (top - bottom) / height_m - 0.5;
      const double reach = std::max(0.4, 0.15 * height_m);
      const double top_margin = top - (ceiling_z - reach);
      const double area_margin = plane.area_m2 - kMinWallAreaM2;
      if (rise_margin >= 0.0 && top_margin >= 0.0 && area_margin >= 0.0 && width_margin >= 0.0) {
        plane.label = PlaneLabel::kWall;
        plane.confidence = std::min({Sure(rise_margin, 0.3), Sure(top_margin, reach), Sure(area_margin, 1.0),
                                     Sure(width_margin, 1.0), Sure((vertical_sin - std::abs(nz)) / vertical_sin, 0.5)});
        continue;
      }
      // Vertical but short, low, narrow or small: how far it falls short of a wall.
      const double shortfall = std::max(
          {-rise_margin / 0.5, -top_margin / height_m, -area_margin / kMinWallAreaM2, -width_margin / kMinWallWidthM});
      plane.confidence = Sure(shortfall, 0.5);
      continue;
    }
    plane.confidence = std::abs(nz) > vertical_sin && std::abs(nz) < horizontal_cos ? 0.9 : 0.7;
  }
}

}  // namespace vantage::thermal_model
