#include "vantage/thermal_model/plane_merging.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <absl/container/flat_hash_set.h>
#include <Eigen/Geometry>

#include "vantage/geometry/angles.hpp"

namespace vantage::thermal_model {

bool Coplanar(const PlaneRegion& a, const PlaneRegion& b, const MergeSettings& settings) {
  if (a.fit.normal.dot(b.fit.normal) < std::cos(Radians(settings.angle_deg))) return false;
  return std::abs(a.fit.normal.dot(b.centroid) - a.fit.offset_m) <= settings.offset_m &&
         std::abs(b.fit.normal.dot(a.centroid) - b.fit.offset_m) <= settings.offset_m;
}

bool Touching(const PlaneRegion& a, const PlaneRegion& b, const MergeSettings& settings) {
  // Boxes farther apart than the gap cannot touch (the ceiling panels between beams, most pairs of a floor's pieces).
  if (((a.box_min - b.box_max).array() > settings.gap_m).any() ||
      ((b.box_min - a.box_max).array() > settings.gap_m).any()) {
    return false;
  }
  const PlaneRegion& first = a.id <= b.id ? a : b;
  const PlaneRegion& second = a.id <= b.id ? b : a;
  const Eigen::Vector3d normal = first.fit.normal;
  const Eigen::Vector3d axis_u =
      (std::abs(normal.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).cross(normal).normalized();
  const Eigen::Vector3d axis_v = normal.cross(axis_u);
  const double cell_m = settings.gap_m / 2.0;
  const auto cell = [&](const Eigen::Vector3d& p, int du, int dv) {
    const auto u = static_cast<std::int64_t>(std::floor(axis_u.dot(p) / cell_m)) + du;
    const auto v = static_cast<std::int64_t>(std::floor(axis_v.dot(p) / cell_m)) + dv;
    return static_cast<std::uint64_t>(u) * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(v);
  };
  absl::flat_hash_set<std::uint64_t> cells;
  for (const Eigen::Vector3d& p : first.support_centroids) cells.insert(cell(p, 0, 0));
  for (const Eigen::Vector3d& p : second.support_centroids) {
    for (int du = -2; du <= 2; ++du) {
      for (int dv = -2; dv <= 2; ++dv) {
        if (cells.contains(cell(p, du, dv))) return true;
      }
    }
  }
  return false;
}

std::vector<std::vector<std::size_t>> MergeGroups(const std::vector<const PlaneRegion*>& regions,
                                                  const MergeSettings& settings) {
  std::vector<std::size_t> parent(regions.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < regions.size(); ++i) {
    for (std::size_t j = i + 1; j < regions.size(); ++j) {
      if (root(i) == root(j)) continue;
      if (Coplanar(*regions[i], *regions[j], settings) && Touching(*regions[i], *regions[j], settings)) {
        const std::size_t ri = root(i);
        const std::size_t rj = root(j);
        parent[std::max(ri, rj)] = std::min(ri, rj);
      }
    }
  }
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::size_t> group_of(regions.size(), regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const std::size_t r = root(i);
    if (group_of[r] == regions.size()) {
      group_of[r] = groups.size();
      groups.emplace_back();
    }
    groups[group_of[r]].push_back(i);
  }
  return groups;
}

}  // namespace vantage::thermal_model
