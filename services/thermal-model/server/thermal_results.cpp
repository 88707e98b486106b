#include "thermal_results.hpp"

#include <algorithm>
#include <unordered_map>

#include "model_conversion.hpp"
#include "vantage/geometry/voxel_key.hpp"
#include "vantage/thermal_model/png_writer.hpp"

namespace vantage::thermal_model {
namespace {

v1::ThermalAnomaly ToProto(const Anomaly& anomaly) {
  v1::ThermalAnomaly out;
  out.set_plane_id(anomaly.plane_id);
  out.set_kind(anomaly.kind == AnomalyKind::kCold ? v1::ANOMALY_KIND_COLD : v1::ANOMALY_KIND_WARM);
  *out.mutable_centre() = ToVector(anomaly.centre_mission);
  out.set_area_m2(anomaly.area_m2);
  out.set_delta_k(anomaly.delta_k);
  out.set_confidence(anomaly.confidence);
  for (const Eigen::Vector3d& vertex : anomaly.outline_mission) *out.add_outline() = ToVector(vertex);
  return out;
}

v1::Door ToProto(const Door& door) {
  v1::Door out;
  out.set_plane_id(door.wall_plane_id);
  *out.mutable_centre() = ToVector(door.centre_mission);
  out.set_width_m(door.width_m);
  out.set_height_m(door.height_m);
  // RoomMap ids are 1..n, 0 for no room: the wire's -1.
  out.add_rooms(door.front_room == 0 ? -1 : static_cast<std::int32_t>(door.front_room));
  out.add_rooms(door.back_room == 0 ? -1 : static_cast<std::int32_t>(door.back_room));
  return out;
}

struct CloudCell {
  Eigen::Vector3d weighted_position = Eigen::Vector3d::Zero();
  double weighted_c = 0.0;
  double weight = 0.0;
};

}  // namespace

v1::ThermalCloud DownsampledThermalCloud(const std::vector<ThermalPoints>& scans, double voxel_m) {
  std::unordered_map<std::uint64_t, CloudCell> cells;
  std::vector<std::uint64_t> order;  // first-seen order, so the same input gives the same cloud
  for (const ThermalPoints& scan : scans) {
    for (std::size_t i = 0; i < scan.points_mission.size(); ++i) {
      const std::uint64_t key = PackedVoxelKey(scan.points_mission[i], voxel_m);
      const auto [it, inserted] = cells.try_emplace(key);
      if (inserted) order.push_back(key);
      const double weight = std::max(1e-6, static_cast<double>(scan.weight.empty() ? 1.0f : scan.weight[i]));
      it->second.weighted_position += weight * scan.points_mission[i];
      it->second.weighted_c += weight * static_cast<double>(scan.temperature_c[i]);
      it->second.weight += weight;
    }
  }
  v1::ThermalCloud cloud;
  cloud.mutable_xyz_m()->Reserve(static_cast<int>(3 * order.size()));
  cloud.mutable_temperature_c()->Reserve(static_cast<int>(order.size()));
  for (const std::uint64_t key : order) {
    const CloudCell& cell = cells.at(key);
    const Eigen::Vector3d position = cell.weighted_position / cell.weight;
    for (int axis = 0; axis < 3; ++axis) cloud.add_xyz_m(static_cast<float>(position[axis]));
    cloud.add_temperature_c(static_cast<float>(cell.weighted_c / cell.weight));
  }
  return cloud;
}

v1::ThermalResults BuildThermalResults(const std::vector<Plane>& planes, const MissionThermal& thermal,
                                       const v1::GetThermalRequest& request, const ThermalResultSettings& settings) {
  v1::ThermalResults results;
  results.set_mission_id(request.mission_id());
  results.set_frame("mission");
  for (const Door& door : FindDoors(planes, settings.doors)) *results.add_doors() = ToProto(door);

  const std::vector<ThermalPoints> scans = thermal.MissionPoints();
  ThermalVoxelModel model(settings.voxels);
  model.SetPlanes(planes);
  for (std::size_t index = 0; index < scans.size(); ++index) model.AddScan(index, scans[index]);
  double area_m2 = 0.0;
  double sensed_m2 = 0.0;
  std::uint64_t sensed_cells = 0;
  for (const PlaneThermalMap& map : model.Maps()) {
    if (!IsStructural(map.label)) continue;
    area_m2 += map.AreaM2();
    sensed_m2 += map.SensedAreaM2();
    for (std::size_t index = 0; index < map.cells.size(); ++index) sensed_cells += map.Sensed(index) ? 1 : 0;
  }
  results.set_structural_area_m2(area_m2);
  results.set_sensed_structural_area_m2(sensed_m2);
  results.set_sensed_structural_share(area_m2 > 0 ? sensed_m2 / area_m2 : 0.0);
  results.set_voxels(sensed_cells);
  for (const std::string& id : thermal.ScanIds()) results.add_scan_ids(id);
  if (scans.empty()) return results;

  for (const Anomaly& anomaly : FindAnomalies(model.Maps(), settings.anomalies)) {
    *results.add_anomalies() = ToProto(anomaly);
  }
  if (!request.without_orthoimages()) {
    for (const PlaneThermalMap& map : model.Maps()) {
      if (!IsStructural(map.label) || map.SensedAreaM2() <= 0.0) continue;
      const Orthoimage orthoimage = RenderOrthoimage(map, settings.orthoimages);
      const std::vector<std::uint8_t> png = EncodePng(orthoimage.image);
      if (png.empty()) continue;
      v1::Orthoimage* out = results.add_orthoimages();
      out->set_plane_id(map.plane_id);
      out->set_png(png.data(), png.size());
      out->set_min_c(orthoimage.scale.min_c);
      out->set_max_c(orthoimage.scale.max_c);
    }
  }
  if (!request.without_cloud()) {
    const double voxel_m = request.cloud_voxel_m() > 0 ? std::max(settings.min_cloud_voxel_m, request.cloud_voxel_m())
                                                       : settings.cloud_voxel_m;
    *results.mutable_cloud() = DownsampledThermalCloud(scans, voxel_m);
  }
  return results;
}

}  // namespace vantage::thermal_model
