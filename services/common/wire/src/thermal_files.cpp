#include "vantage/wire/thermal_files.hpp"

#include <cstring>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace vantage {
namespace {

nlohmann::json Xyz(const v1::Vector3& vector) { return nlohmann::json::array({vector.x(), vector.y(), vector.z()}); }

}  // namespace

std::string ThermalPly(const v1::ThermalCloud& cloud, const std::string& comment) {
  const std::size_t count =
      std::min(static_cast<std::size_t>(cloud.temperature_c_size()), static_cast<std::size_t>(cloud.xyz_m_size()) / 3);
  std::string out = "ply\nformat binary_little_endian 1.0\n";
  if (!comment.empty()) out += "comment " + comment + "\n";
  out += "element vertex " + std::to_string(count) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty float temperature\nend_header\n";
  const std::size_t header = out.size();
  out.resize(header + count * 4 * sizeof(float));
  char* cursor = out.data() + header;
  // Little-endian hosts only (x86-64, aarch64), as WritePly.
  for (std::size_t i = 0; i < count; ++i) {
    const float vertex[4] = {cloud.xyz_m(static_cast<int>(3 * i)), cloud.xyz_m(static_cast<int>(3 * i + 1)),
                             cloud.xyz_m(static_cast<int>(3 * i + 2)), cloud.temperature_c(static_cast<int>(i))};
    std::memcpy(cursor, vertex, sizeof(vertex));
    cursor += sizeof(vertex);
  }
  return out;
}

void WriteThermalPly(const std::string& path, const v1::ThermalCloud& cloud, const std::string& comment) {
  const std::string bytes = ThermalPly(cloud, comment);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error(path + ": short write");
}

std::string AnomaliesJson(const v1::ThermalResults& results) {
  nlohmann::json anomalies = nlohmann::json::array();
  for (const v1::ThermalAnomaly& anomaly : results.anomalies()) {
    nlohmann::json outline = nlohmann::json::array();
    for (const v1::Vector3& vertex : anomaly.outline()) outline.push_back(Xyz(vertex));
    anomalies.push_back({{"plane_id", anomaly.plane_id()},
                         {"kind", anomaly.kind() == v1::ANOMALY_KIND_WARM ? "warm" : "cold"},
                         {"centre", Xyz(anomaly.centre())},
                         {"area_m2", anomaly.area_m2()},
                         {"delta_k", anomaly.delta_k()},
                         {"confidence", anomaly.confidence()},
                         {"outline", std::move(outline)}});
  }
  return anomalies.dump(1);
}

std::string DoorsJson(const v1::ThermalResults& results) {
  nlohmann::json doors = nlohmann::json::array();
  for (const v1::Door& door : results.doors()) {
    doors.push_back({{"plane_id", door.plane_id()},
                     {"centre", Xyz(door.centre())},
                     {"width_m", door.width_m()},
                     {"height_m", door.height_m()},
                     {"rooms", std::vector<int>(door.rooms().begin(), door.rooms().end())}});
  }
  const nlohmann::json body = {{"doors", std::move(doors)},
                               {"structural_area_m2", results.structural_area_m2()},
                               {"sensed_structural_area_m2", results.sensed_structural_area_m2()},
                               {"sensed_structural_share", results.sensed_structural_share()}};
  return body.dump(1);
}

const v1::Orthoimage* FindOrthoimage(const v1::ThermalResults& results, std::uint32_t plane_id) {
  for (const v1::Orthoimage& image : results.orthoimages()) {
    if (image.plane_id() == plane_id) return &image;
  }
  return nullptr;
}

}  // namespace vantage
