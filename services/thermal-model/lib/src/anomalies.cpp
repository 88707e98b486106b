#include "vantage/thermal_model/anomalies.hpp"

#include <algorithm>
#include <cmath>

#include "vantage/geometry/settings_check.hpp"
#include "vantage/geometry/statistics.hpp"
#include "vantage/thermal_model/plane_projection.hpp"

namespace vantage::thermal_model {

namespace {

// A connected set of voxels deviating the same way.
struct Region {
  AnomalyKind kind = AnomalyKind::kCold;
  std::vector<std::size_t> cells;
};

// Each sensed voxel's deviation from the baseline, NaN where there is none.
std::vector<double> Deviations(const PlaneThermalMap& map, const ThermalBaseline& baseline) {
  std::vector<double> deviation(map.cells.size(), std::nan(""));
  for (int row = 0; row < map.rows; ++row) {
    for (int column = 0; column < map.columns; ++column) {
      const std::size_t index = map.Index(column, row);
      if (map.Sensed(index)) deviation[index] = map.cells[index].mean_c - baseline.At(map.CellCentreUv(column, row));
    }
  }
  return deviation;
}

// -1 cold, +1 warm, 0 within the threshold (or no data).
std::vector<int> Flags(const std::vector<double>& deviation, double threshold_k) {
  std::vector<int> flag(deviation.size(), 0);
  for (std::size_t i = 0; i < deviation.size(); ++i) {
    if (deviation[i] > threshold_k) flag[i] = 1;
    if (deviation[i] < -threshold_k) flag[i] = -1;
  }
  return flag;
}

// 4-connected flood fill of same-flag voxels, in raster order (deterministic).
std::vector<Region> ConnectedRegions(const PlaneThermalMap& map, const std::vector<int>& flag) {
  std::vector<Region> regions;
  std::vector<std::uint8_t> seen(flag.size(), 0);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < flag.size(); ++seed) {
    if (flag[seed] == 0 || seen[seed] != 0) continue;
    Region region;
    region.kind = flag[seed] < 0 ? AnomalyKind::kCold : AnomalyKind::kWarm;
    stack.assign(1, seed);
    seen[seed] = 1;
    while (!stack.empty()) {
      const std::size_t index = stack.back();
      stack.pop_back();
      region.cells.push_back(index);
      const int column = static_cast<int>(index % static_cast<std::size_t>(map.columns));
      const int row = static_cast<int>(index / static_cast<std::size_t>(map.columns));
      const int neighbours[4][2] = {{column - 1, row}, {column + 1, row}, {column, row - 1}, {column, row + 1}};
      for (const auto& [c, r] : neighbours) {
        if (c < 0 || r < 0 || c >= map.columns || r >= map.rows) continue;
        const std::size_t next = map.Index(c, r);
        if (seen[next] != 0 || flag[next] != flag[seed]) continue;
        seen[next] = 1;
        stack.push_back(next);
      }
    }
    std::sort(region.cells.begin(), region.cells.end());
    regions.push_back(std::move(region));
  }
  return regions;
}

// The median deviation of the region's core (voxels whose 8 neighbours are all in it), the edge voxels straddling
// the anomaly's border only diluting it; of every voxel when the region is too thin to have a core.
double RegionDelta(const PlaneThermalMap& map, const Region& region, const std::vector<double>& deviation) {
  std::vector<std::uint8_t> member(map.cells.size(), 0);
  for (std::size_t index : region.cells) member[index] = 1;
  std::vector<double> all;
  std::vector<double> core;
  for (std::size_t index : region.cells) {
    all.push_back(deviation[index]);
    const int column = static_cast<int>(index % static_cast<std::size_t>(map.columns));
    const int row = static_cast<int>(index / static_cast<std::size_t>(map.columns));
    bool inner = true;
    for (int dr = -1; dr <= 1 && inner; ++dr) {
      for (int dc = -1; dc <= 1 && inner; ++dc) {
        const int c = column + dc;
        const int r = row + dr;
        inner = c >= 0 && r >= 0 && c < map.columns && r < map.rows && member[map.Index(c, r)] != 0;
      }
    }
    if (inner) core.push_back(deviation[index]);
  }
  return Median(core.size() >= 3 ? std::move(core) : std::move(all));
}

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// The convex hull (Andrew's monotone chain) of the region's voxel corners, counter-clockwise in (u, v).
std::vector<Eigen::Vector2d> ConvexOutline(const PlaneThermalMap& map, const Region& region) {
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t index : region.cells) {
    const int column = static_cast<int>(index % static_cast<std::size_t>(map.columns));
    const int row = static_cast<int>(index / static_cast<std::size_t>(map.columns));
    for (int dc = 0; dc <= 1; ++dc) {
      for (int dr = 0; dr <= 1; ++dr)
        corners.push_back(map.min_uv + map.cell_m * Eigen::Vector2d(column + dc, row + dr));
    }
  }
  std::sort(corners.begin(), corners.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  if (corners.size() < 3) return corners;
  std::vector<Eigen::Vector2d> hull(2 * corners.size());
  std::size_t size = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    while (size >= 2 && Cross(hull[size - 2], hull[size - 1], corners[i]) <= 0) --size;
    hull[size++] = corners[i];
  }
  for (std::size_t i = corners.size() - 1, lower = size + 1; i-- > 0;) {
    while (size >= lower && Cross(hull[size - 2], hull[size - 1], corners[i]) <= 0) --size;
    hull[size++] = corners[i];
  }
  hull.resize(size - 1);
  return hull;
}

// 0 at the detection threshold, towards 1 as ΔT clears it by several σ, as the region grows past the smallest
// reportable and as its voxels hold more points.
double Confidence(double delta_k, double threshold_k, double sigma_k, std::size_t cells, double mean_count,
                  const AnomalySettings& settings) {
  const double contrast = 1.0 - std::exp(-std::max(0.0, std::abs(delta_k) - threshold_k) / sigma_k);
  const double size = 1.0 - std::exp(-static_cast<double>(cells) / (2.0 * settings.min_cells));
  const double support = 1.0 - std::exp(-mean_count / 2.0);
  return std::clamp(contrast * size * support, 0.0, 1.0);
}

Anomaly Describe(const PlaneThermalMap& map, const Region& region, const std::vector<double>& deviation,
                 double threshold_k, double sigma_k, const AnomalySettings& settings) {
  Anomaly anomaly;
  anomaly.plane_id = map.plane_id;
  anomaly.kind = region.kind;
  anomaly.cells = static_cast<std::uint32_t>(region.cells.size());
  anomaly.area_m2 = static_cast<double>(region.cells.size()) * map.cell_m * map.cell_m;
  anomaly.delta_k = RegionDelta(map, region, deviation);
  anomaly.noise_k = sigma_k;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double points = 0.0;
  for (std::size_t index : region.cells) {
    const int column = static_cast<int>(index % static_cast<std::size_t>(map.columns));
    const int row = static_cast<int>(index / static_cast<std::size_t>(map.columns));
    centre += map.CellCentreUv(column, row);
    points += map.cells[index].count;
  }
  const double cells = static_cast<double>(region.cells.size());
  anomaly.centre_mission = LiftFromPlane(centre / cells, map.frame);
  for (const Eigen::Vector2d& corner : ConvexOutline(map, region)) {
    anomaly.outline_mission.push_back(LiftFromPlane(corner, map.frame));
  }
  anomaly.confidence = Confidence(anomaly.delta_k, threshold_k, sigma_k, region.cells.size(), points / cells, settings);
  return anomaly;
}

}  // namespace

std::optional<std::string> AnomalySettings::Validate() const {
  SettingsCheck check;
  check.Above("sigma_factor", sigma_factor, 0.0, 100.0, "(σ)")
      .Range("min_delta_k", min_delta_k, 0.0, 100.0, "K")
      .Range("min_area_m2", min_area_m2, 0.0, 100.0, "m²")
      .Count("min_cells", min_cells, 1, 1'000'000, "voxels")
      .Count("min_plane_cells", min_plane_cells, 3, 100'000'000, "voxels");
  return check.error();
}

std::string_view AnomalyKindName(AnomalyKind kind) { return kind == AnomalyKind::kCold ? "cold" : "warm"; }

std::vector<Anomaly> FindPlaneAnomalies(const PlaneThermalMap& map, const AnomalySettings& settings) {
  const std::optional<ThermalBaseline> baseline = FitBaseline(map, settings);
  if (!baseline) return {};
  const double threshold_k = std::max(settings.sigma_factor * baseline->sigma_k, settings.min_delta_k);
  const std::vector<double> deviation = Deviations(map, *baseline);
  std::vector<Anomaly> anomalies;
  for (const Region& region : ConnectedRegions(map, Flags(deviation, threshold_k))) {
    const double area_m2 = static_cast<double>(region.cells.size()) * map.cell_m * map.cell_m;
    if (region.cells.size() < settings.min_cells || area_m2 < settings.min_area_m2) continue;
    anomalies.push_back(Describe(map, region, deviation, threshold_k, baseline->sigma_k, settings));
  }
  std::stable_sort(anomalies.begin(), anomalies.end(), [](const Anomaly& a, const Anomaly& b) {
    return std::abs(a.delta_k) * a.area_m2 > std::abs(b.delta_k) * b.area_m2;
  });
  return anomalies;
}

std::vector<Anomaly> FindAnomalies(const std::vector<PlaneThermalMap>& maps, const AnomalySettings& settings) {
  std::vector<Anomaly> anomalies;
  for (const PlaneThermalMap& map : maps) {
    if (!IsStructural(map.label)) continue;
    for (Anomaly& anomaly : FindPlaneAnomalies(map, settings)) anomalies.push_back(std::move(anomaly));
  }
  return anomalies;
}

}  // namespace vantage::thermal_model
