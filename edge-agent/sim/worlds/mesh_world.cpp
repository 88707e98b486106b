#include "sim/worlds/mesh_world.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "sim/sensors/ray_caster.hpp"

namespace vantage::sim {
namespace {

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::optional<SurfaceClass> ClassFromKeywords(const std::string& name) {
  const std::string lower = Lower(name);
  struct Keyword {
    const char* word;
    SurfaceClass surface_class;
  };
  // Most specific first: a "wall window" is a window, a "floor duct" a duct.
  static const Keyword kKeywords[] = {{"door", SurfaceClass::kDoor},       {"window", SurfaceClass::kWindow},
                                      {"glazing", SurfaceClass::kWindow},  {"duct", SurfaceClass::kDuct},
                                      {"pipe", SurfaceClass::kPipe},       {"column", SurfaceClass::kColumn},
                                      {"pillar", SurfaceClass::kColumn},   {"beam", SurfaceClass::kBeam},
                                      {"ceiling", SurfaceClass::kCeiling}, {"roof", SurfaceClass::kCeiling},
                                      {"floor", SurfaceClass::kFloor},     {"furniture", SurfaceClass::kFurniture},
                                      {"table", SurfaceClass::kFurniture}, {"desk", SurfaceClass::kFurniture},
                                      {"chair", SurfaceClass::kFurniture}, {"cabinet", SurfaceClass::kFurniture},
                                      {"shelf", SurfaceClass::kFurniture}, {"sofa", SurfaceClass::kFurniture},
                                      {"wall", SurfaceClass::kWall}};
  for (const Keyword& keyword : kKeywords) {
    if (lower.find(keyword.word) != std::string::npos) return keyword.surface_class;
  }
  return std::nullopt;
}

}  // namespace

World MeshWorld(const std::string& name, NamedMesh named, const MeshClassMap& map, const MeshWorldSettings& settings) {
  World world;
  world.name = name;
  world.mesh = std::move(named.mesh);
  TriangleMesh& mesh = world.mesh;
  for (Eigen::Vector3d& v : mesh.vertices) {
    if (map.y_up) v = Eigen::Vector3d(v.x(), -v.z(), v.y());
    v *= map.scale;
  }
  double min_z = std::numeric_limits<double>::max(), max_z = std::numeric_limits<double>::lowest();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    min_z = std::min(min_z, v.z());
    max_z = std::max(max_z, v.z());
  }

  world.thermal.base_k.resize(mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const TriangleLabels& labels = named.labels[t];
    std::optional<SurfaceClass> surface_class;
    std::optional<double> temperature;
    for (int index : {labels.material, labels.group}) {
      if (index < 0) continue;
      const std::string& label = named.names[static_cast<std::size_t>(index)];
      if (!surface_class && map.classes.count(label)) surface_class = map.classes.at(label);
      if (!temperature && map.temperatures_k.count(label)) temperature = map.temperatures_k.at(label);
    }
    for (int index : {labels.material, labels.group}) {
      if (!surface_class && index >= 0) surface_class = ClassFromKeywords(named.names[static_cast<std::size_t>(index)]);
    }
    if (!surface_class) surface_class = map.default_class;
    if (!surface_class) {
      const auto& tri = mesh.triangles[t];
      const Eigen::Vector3d& a = mesh.vertices[tri[0]];
      const Eigen::Vector3d normal = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a).normalized();
      const double z = (a.z() + mesh.vertices[tri[1]].z() + mesh.vertices[tri[2]].z()) / 3;
      surface_class = std::abs(normal.z()) < settings.horizontal_normal_z ? SurfaceClass::kWall
                      : z < (min_z + max_z) / 2                           ? SurfaceClass::kFloor
                                                                          : SurfaceClass::kCeiling;
    }
    mesh.classes[t] = *surface_class;
    if (!temperature && map.thermal.by_class_k.count(*surface_class))
      temperature = map.thermal.by_class_k.at(*surface_class);
    world.thermal.base_k[t] =
        static_cast<float>(temperature.value_or(map.thermal.ambient_k.value_or(map.default_temperature_k)));
  }
  world.thermal.patches = map.thermal.patches;

  // Free floor: from below the model, the first surface up is horizontal floor and the next is above the clearance.
  double min_x = std::numeric_limits<double>::max(), min_y = min_x, max_x = std::numeric_limits<double>::lowest(),
         max_y = max_x;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    min_x = std::min(min_x, v.x());
    min_y = std::min(min_y, v.y());
    max_x = std::max(max_x, v.x());
    max_y = std::max(max_y, v.y());
  }
  world.floor = FloorGrid::Blocked(min_x, min_y, max_x, max_y, settings.floor_resolution_m);
  const RayCaster caster(mesh);
  const double below = min_z - 1.0, reach = max_z - min_z + 2.0;
  std::vector<Eigen::Vector3f> up(static_cast<std::size_t>(world.floor.width), Eigen::Vector3f(0, 0, 1));
  for (int j = 0; j < world.floor.height; ++j) {
    const double y = min_y + (j + 0.5) * settings.floor_resolution_m;
    for (int i = 0; i < world.floor.width; ++i) {
      const double x = min_x + (i + 0.5) * settings.floor_resolution_m;
      const RayHit ground = caster.Cast(Eigen::Vector3d(x, y, below), Eigen::Vector3d::UnitZ(), reach);
      if (!ground.hit || mesh.classes[ground.triangle] != SurfaceClass::kFloor ||
          std::abs(ground.normal.z()) < settings.horizontal_normal_z) {
        continue;
      }
      const double floor_z = below + ground.distance_m;
      const RayHit over = caster.Cast(Eigen::Vector3d(x, y, floor_z + 1e-3), Eigen::Vector3d::UnitZ(), reach);
      if (over.hit && over.distance_m < settings.clearance_height_m) continue;
      world.floor.free[static_cast<std::size_t>(j) * world.floor.width + i] = 1;
    }
  }

  // The start: where the base can turn on the spot, nearest the middle of all such places.
  const Footprint footprint;
  const double turning_radius = std::hypot(footprint.length_m / 2, footprint.width_m / 2) + footprint.clearance_m;
  const FloorGrid turnable = world.floor.Eroded(turning_radius);
  double sum_x = 0, sum_y = 0;
  std::size_t count = 0;
  auto centre_of = [&](std::size_t index, double& x, double& y) {
    x = turnable.origin_x_m + (static_cast<double>(index % turnable.width) + 0.5) * turnable.resolution_m;
    y = turnable.origin_y_m + (static_cast<double>(index / turnable.width) + 0.5) * turnable.resolution_m;
  };
  for (std::size_t index = 0; index < turnable.free.size(); ++index) {
    if (!turnable.free[index]) continue;
    double x, y;
    centre_of(index, x, y);
    sum_x += x;
    sum_y += y;
    ++count;
  }
  if (count == 0) throw MeshFileError(name + ": no free floor where the base could stand");
  const double centre_x = sum_x / static_cast<double>(count), centre_y = sum_y / static_cast<double>(count);
  double best = std::numeric_limits<double>::max();
  for (std::size_t index = 0; index < turnable.free.size(); ++index) {
    if (!turnable.free[index]) continue;
    double x, y;
    centre_of(index, x, y);
    const double d = std::hypot(x - centre_x, y - centre_y);
    if (d < best) {
      best = d;
      world.default_start = {x, y, 0.0};
    }
  }
  return world;
}

World LoadMeshWorld(const std::string& path, const MeshWorldSettings& settings) {
  NamedMesh mesh = ReadMeshFile(path);
  const std::string side_file = path + ".json";
  const MeshClassMap map = std::filesystem::exists(side_file) ? ReadMeshClassMap(side_file) : MeshClassMap{};
  World world = MeshWorld(path, std::move(mesh), map, settings);
  CheckPatchesLieOnSurfaces(world.mesh, world.thermal.patches, side_file + ": ");
  return world;
}

}  // namespace vantage::sim
