#include "vantage/wire/planes_files.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>  // ordered_json: the keys in the order planes.json documents them

namespace vantage {
namespace {

nlohmann::ordered_json Vector(const v1::Vector3& vector) {
  return nlohmann::ordered_json::array({vector.x(), vector.y(), vector.z()});
}

nlohmann::ordered_json Ring(const google::protobuf::RepeatedPtrField<v1::Vector3>& vertices) {
  nlohmann::ordered_json ring = nlohmann::ordered_json::array();
  for (const v1::Vector3& vertex : vertices) ring.push_back(Vector(vertex));
  return ring;
}

nlohmann::ordered_json PlaneJson(const v1::Plane& plane) {
  nlohmann::ordered_json holes = nlohmann::ordered_json::array();
  for (const v1::Ring& hole : plane.holes()) holes.push_back(Ring(hole.vertices()));
  nlohmann::ordered_json triangles = nlohmann::ordered_json::array();
  for (int i = 0; i + 2 < plane.triangles_size(); i += 3) {
    triangles.push_back({plane.triangles(i), plane.triangles(i + 1), plane.triangles(i + 2)});
  }
  return {{"id", plane.id()},
          {"label", PlaneLabelWord(plane.label())},
          {"confidence", plane.confidence()},
          {"normal", Vector(plane.normal())},
          {"offset_m", plane.offset_m()},
          {"centroid", Vector(plane.centroid())},
          {"vertices", Ring(plane.vertices())},
          {"holes", std::move(holes)},
          {"triangles", std::move(triangles)},
          {"area_m2", plane.area_m2()},
          {"points", plane.points()},
          {"rmse_m", plane.rmse_m()}};
}

// The plane's vertices in the order its triangle indices count them: the outline, then each hole.
std::vector<const v1::Vector3*> IndexedVertices(const v1::Plane& plane) {
  std::vector<const v1::Vector3*> vertices;
  for (const v1::Vector3& vertex : plane.vertices()) vertices.push_back(&vertex);
  for (const v1::Ring& hole : plane.holes()) {
    for (const v1::Vector3& vertex : hole.vertices()) vertices.push_back(&vertex);
  }
  return vertices;
}

}  // namespace

std::string PlaneLabelWord(v1::PlaneLabel label) {
  switch (label) {
    case v1::PLANE_LABEL_WALL:
      return "wall";
    case v1::PLANE_LABEL_FLOOR:
      return "floor";
    case v1::PLANE_LABEL_CEILING:
      return "ceiling";
    default:
      return "other";
  }
}

std::string PlanesJson(const v1::PlaneModel& model) {
  nlohmann::ordered_json planes = nlohmann::ordered_json::array();
  for (const v1::Plane& plane : model.planes()) planes.push_back(PlaneJson(plane));
  nlohmann::ordered_json scan_ids = nlohmann::ordered_json::array();
  for (const std::string& id : model.scan_ids()) scan_ids.push_back(id);
  const nlohmann::ordered_json document = {{"frame", model.frame().empty() ? "mission" : model.frame()},
                                           {"planes", std::move(planes)},
                                           {"scan_ids", std::move(scan_ids)},
                                           {"updated_at", model.updated_at()}};
  return document.dump() + "\n";
}

std::string PlanesObj(const v1::PlaneModel& model) {
  std::string obj = fmt::format("# vantage plane model, {} frame, {} planes\n",
                                model.frame().empty() ? "mission" : model.frame(), model.planes_size());
  // OBJ indices are global and 1-based; vertices and normals may be listed before the group that uses them, so
  // each plane writes its own right before its faces.
  std::size_t vertices_written = 0;
  std::size_t normals_written = 0;
  for (const v1::PlaneLabel label :
       {v1::PLANE_LABEL_WALL, v1::PLANE_LABEL_FLOOR, v1::PLANE_LABEL_CEILING, v1::PLANE_LABEL_OTHER}) {
    bool group_open = false;
    for (const v1::Plane& plane : model.planes()) {
      if (PlaneLabelWord(plane.label()) != PlaneLabelWord(label) || plane.triangles_size() < 3) continue;
      const std::vector<const v1::Vector3*> vertices = IndexedVertices(plane);
      bool indices_valid = plane.triangles_size() % 3 == 0;
      for (const std::uint32_t index : plane.triangles()) indices_valid = indices_valid && index < vertices.size();
      if (!indices_valid) continue;  // a malformed plane is left out rather than written as a broken file
      if (!group_open) {
        obj += "g " + PlaneLabelWord(label) + "\n";
        group_open = true;
      }
      obj +=
          fmt::format("# plane {} confidence {:.3f} area {:.3f} m2\n", plane.id(), plane.confidence(), plane.area_m2());
      for (const v1::Vector3* vertex : vertices) {
        obj += fmt::format("v {:.6f} {:.6f} {:.6f}\n", vertex->x(), vertex->y(), vertex->z());
      }
      obj += fmt::format("vn {:.6f} {:.6f} {:.6f}\n", plane.normal().x(), plane.normal().y(), plane.normal().z());
      ++normals_written;
      for (int i = 0; i < plane.triangles_size(); i += 3) {
        const std::array<std::size_t, 3> corner = {vertices_written + plane.triangles(i) + 1,
                                                   vertices_written + plane.triangles(i + 1) + 1,
                                                   vertices_written + plane.triangles(i + 2) + 1};
        obj += fmt::format("f {0}//{3} {1}//{3} {2}//{3}\n", corner[0], corner[1], corner[2], normals_written);
      }
      vertices_written += vertices.size();
    }
  }
  return obj;
}

}  // namespace vantage
