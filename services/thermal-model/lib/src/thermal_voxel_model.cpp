#include "vantage/thermal_model/thermal_voxel_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vantage/geometry/settings_check.hpp"
#include "vantage/thermal_model/plane_projection.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {

namespace {

std::vector<Eigen::Vector2d> ProjectRing(const std::vector<Eigen::Vector3d>& ring, const PlaneFrame& frame) {
  return ProjectOntoPlane(ring, frame);
}

// The sums of one voxel over every scan, before they become a mean and a spread.
struct Accumulator {
  double weight = 0.0;
  double weighted_c = 0.0;
  double weighted_c2 = 0.0;
  std::uint32_t count = 0;
};

ThermalCell Finish(const Accumulator& sums) {
  ThermalCell cell;
  cell.count = sums.count;
  cell.weight = static_cast<float>(sums.weight);
  if (sums.weight <= 0.0) return cell;
  const double mean = sums.weighted_c / sums.weight;
  const double variance = std::max(0.0, sums.weighted_c2 / sums.weight - mean * mean);
  cell.mean_c = static_cast<float>(mean);
  cell.spread_k = static_cast<float>(std::sqrt(variance));
  return cell;
}

}  // namespace

std::optional<std::string> ThermalVoxelSettings::Validate() const {
  SettingsCheck check;
  // Below 1 cm a floor's raster outgrows memory; above 50 cm a thermal bridge is one voxel.
  check.Range("cell_m", cell_m, 0.01, 0.5, "m")
      .Above("max_plane_distance_m", max_plane_distance_m, 0.0, 0.5, "m")
      .Count("min_points", min_points, 1, 10'000, "points");
  return check.error();
}

bool IsStructural(PlaneLabel label) {
  return label == PlaneLabel::kWall || label == PlaneLabel::kFloor || label == PlaneLabel::kCeiling;
}

Eigen::Vector3d PlaneThermalMap::CellCentreMission(int column, int row) const {
  return LiftFromPlane(CellCentreUv(column, row), frame);
}

double PlaneThermalMap::AreaM2() const {
  const auto count = std::count(inside.begin(), inside.end(), std::uint8_t{1});
  return static_cast<double>(count) * cell_m * cell_m;
}

double PlaneThermalMap::SensedAreaM2() const {
  std::size_t count = 0;
  for (std::size_t index = 0; index < cells.size(); ++index) count += Sensed(index) ? 1 : 0;
  return static_cast<double>(count) * cell_m * cell_m;
}

double PlaneThermalMap::SensedShare() const {
  const double area = AreaM2();
  return area > 0.0 ? SensedAreaM2() / area : 0.0;
}

double StructuralSensedShare(const std::vector<PlaneThermalMap>& maps) {
  double area = 0.0;
  double sensed = 0.0;
  for (const PlaneThermalMap& map : maps) {
    if (!IsStructural(map.label)) continue;
    area += map.AreaM2();
    sensed += map.SensedAreaM2();
  }
  return area > 0.0 ? sensed / area : 0.0;
}

PlaneThermalMap EmptyThermalMap(const Plane& plane, const ThermalVoxelSettings& settings) {
  PlaneThermalMap map;
  map.plane_id = plane.id;
  map.label = plane.label;
  map.cell_m = settings.cell_m;
  map.min_points = settings.min_points;
  map.frame = FrameOnPlane(plane.normal, plane.offset_m, plane.centroid);
  map.polygon.outline = ProjectRing(plane.vertices, map.frame);
  for (const auto& hole : plane.holes) map.polygon.holes.push_back(ProjectRing(hole, map.frame));
  if (map.polygon.outline.size() < 3) return map;
  Eigen::Vector2d low = map.polygon.outline.front();
  Eigen::Vector2d high = low;
  for (const Eigen::Vector2d& vertex : map.polygon.outline) {
    low = low.cwiseMin(vertex);
    high = high.cwiseMax(vertex);
  }
  // The grid is aligned to whole cells from the frame's origin, so a plane that grows keeps its voxels.
  map.min_uv = (low / map.cell_m).array().floor().matrix() * map.cell_m;
  map.columns = std::max(1, static_cast<int>(std::ceil((high.x() - map.min_uv.x()) / map.cell_m)));
  map.rows = std::max(1, static_cast<int>(std::ceil((high.y() - map.min_uv.y()) / map.cell_m)));
  const std::size_t size = static_cast<std::size_t>(map.columns) * static_cast<std::size_t>(map.rows);
  map.inside.assign(size, 0);
  map.cells.assign(size, ThermalCell{});
  for (int row = 0; row < map.rows; ++row) {
    for (int column = 0; column < map.columns; ++column) {
      map.inside[map.Index(column, row)] = Contains(map.polygon, map.CellCentreUv(column, row)) ? 1 : 0;
    }
  }
  return map;
}

ThermalVoxelModel::ThermalVoxelModel(ThermalVoxelSettings settings) : settings_(settings) {}

void ThermalVoxelModel::SetPlanes(const std::vector<Plane>& planes) {
  maps_.clear();
  for (const Plane& plane : planes) {
    if (IsStructural(plane.label)) maps_.push_back(EmptyThermalMap(plane, settings_));
  }
  for (auto& [scan_id, points] : scans_) binned_[scan_id] = BinScan(points);
  Rebuild();
}

void ThermalVoxelModel::AddScan(std::uint64_t scan_id, ThermalPoints points) {
  binned_[scan_id] = BinScan(points);
  scans_[scan_id] = std::move(points);
  Rebuild();
}

void ThermalVoxelModel::RemoveScan(std::uint64_t scan_id) {
  scans_.erase(scan_id);
  binned_.erase(scan_id);
  Rebuild();
}

const PlaneThermalMap* ThermalVoxelModel::MapOf(std::uint32_t plane_id) const {
  for (const PlaneThermalMap& map : maps_) {
    if (map.plane_id == plane_id) return &map;
  }
  return nullptr;
}

// Each point to the voxel of the nearest plane within max_plane_distance_m whose polygon holds it; the scan's sums
// per voxel, sorted by (map, cell).
std::vector<ThermalVoxelModel::CellSums> ThermalVoxelModel::BinScan(const ThermalPoints& points) const {
  const std::size_t count = std::min({points.points_mission.size(), points.temperature_c.size(), points.weight.size()});
  std::vector<CellSums> hits;
  hits.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double temperature = points.temperature_c[i];
    const double weight = points.weight[i];
    if (!std::isfinite(temperature) || !(weight > 0.0) || !std::isfinite(weight)) continue;
    const Eigen::Vector3d& point = points.points_mission[i];
    double best = std::numeric_limits<double>::infinity();
    CellSums hit;
    for (std::size_t m = 0; m < maps_.size(); ++m) {
      const PlaneThermalMap& map = maps_[m];
      if (map.columns == 0) continue;
      const Eigen::Vector3d relative = point - map.frame.origin;
      const double distance = std::abs(relative.dot(map.frame.normal));
      if (distance > settings_.max_plane_distance_m || distance >= best) continue;
      const Eigen::Vector2d uv(relative.dot(map.frame.axis_u), relative.dot(map.frame.axis_v));
      const Eigen::Vector2d at = (uv - map.min_uv) / map.cell_m;
      const int column = static_cast<int>(std::floor(at.x()));
      const int row = static_cast<int>(std::floor(at.y()));
      if (column < 0 || row < 0 || column >= map.columns || row >= map.rows) continue;
      const std::size_t index = map.Index(column, row);
      if (map.inside[index] == 0) continue;
      best = distance;
      hit.map = static_cast<std::uint32_t>(m);
      hit.cell = static_cast<std::uint32_t>(index);
    }
    if (!std::isfinite(best)) continue;
    hit.weight = weight;
    hit.weighted_c = weight * temperature;
    hit.weighted_c2 = weight * temperature * temperature;
    hit.count = 1;
    hits.push_back(hit);
  }
  std::stable_sort(hits.begin(), hits.end(), [](const CellSums& a, const CellSums& b) {
    return a.map != b.map ? a.map < b.map : a.cell < b.cell;
  });
  std::vector<CellSums> merged;
  for (const CellSums& hit : hits) {
    if (!merged.empty() && merged.back().map == hit.map && merged.back().cell == hit.cell) {
      merged.back().weight += hit.weight;
      merged.back().weighted_c += hit.weighted_c;
      merged.back().weighted_c2 += hit.weighted_c2;
      merged.back().count += 1;
    } else {
      merged.push_back(hit);
    }
  }
  return merged;
}

// Every scan's sums in scan-id order, then each voxel's mean and spread.
void ThermalVoxelModel::Rebuild() {
  std::vector<std::vector<Accumulator>> sums(maps_.size());
  for (std::size_t m = 0; m < maps_.size(); ++m) sums[m].assign(maps_[m].cells.size(), Accumulator{});
  for (const auto& [scan_id, binned] : binned_) {
    for (const CellSums& cell : binned) {
      Accumulator& into = sums[cell.map][cell.cell];
      into.weight += cell.weight;
      into.weighted_c += cell.weighted_c;
      into.weighted_c2 += cell.weighted_c2;
      into.count += cell.count;
    }
  }
  for (std::size_t m = 0; m < maps_.size(); ++m) {
    for (std::size_t index = 0; index < sums[m].size(); ++index) maps_[m].cells[index] = Finish(sums[m][index]);
  }
}

}  // namespace vantage::thermal_model
