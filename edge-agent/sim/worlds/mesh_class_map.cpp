// The mesh side file (`<mesh file>.json`): which names are which class, temperatures, axes and scale.
#include "sim/worlds/mesh_class_map.hpp"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

namespace vantage::sim {
namespace {

SurfaceClass ParseClass(const std::string& name, const std::string& where) {
  const auto parsed = SurfaceClassFromName(name);
  if (!parsed)
    throw MeshFileError(
        where + "'" + name +
        "' is not a surface class (wall, floor, ceiling, column, beam, door, window, duct, pipe, furniture)");
  return *parsed;
}

double CheckedTemperature(double kelvin, const std::string& where) {
  if (!(kelvin >= kMinSideFileTemperatureK && kelvin <= kMaxSideFileTemperatureK)) {
    throw MeshFileError(where + std::to_string(kelvin) + " K is outside [" + std::to_string(kMinSideFileTemperatureK) +
                        ", " + std::to_string(kMaxSideFileTemperatureK) + "] K");
  }
  return kelvin;
}

}  // namespace

MeshClassMap ReadMeshClassMap(const std::string& json_path) {
  std::ifstream in(json_path);
  if (!in) throw MeshFileError(json_path + ": cannot open");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw MeshFileError(json_path + ": " + error.what());
  }
  MeshClassMap map;
  const std::string where = json_path + ": ";
  try {
    if (!json.is_object()) throw MeshFileError(where + "the side file must hold a JSON object");
    for (const auto& [key, value] : json.items()) {
      if (key == "classes") {
        for (const auto& [name, class_name] : value.items()) {
          map.classes[name] = ParseClass(class_name.get<std::string>(), where + "classes." + name + ": ");
        }
      } else if (key == "temperatures_k") {
        for (const auto& [name, kelvin] : value.items()) {
          map.temperatures_k[name] = CheckedTemperature(kelvin.get<double>(), where + "temperatures_k." + name + ": ");
        }
      } else if (key == "default_class") {
        map.default_class = ParseClass(value.get<std::string>(), where + "default_class: ");
      } else if (key == "default_temperature_k") {
        map.default_temperature_k = CheckedTemperature(value.get<double>(), where + "default_temperature_k: ");
      } else if (key == "up_axis") {
        const std::string axis = value.get<std::string>();
        if (axis != "y" && axis != "z")
          throw MeshFileError(where + "up_axis must be \"y\" or \"z\", not \"" + axis + "\"");
        map.y_up = axis == "y";
      } else if (key == "thermal") {
        map.thermal = ParseThermalSection(value, where);
      } else if (key == "scale") {
        map.scale = value.get<double>();
        if (!(map.scale >= kMinSideFileScale && map.scale <= kMaxSideFileScale)) {
          throw MeshFileError(where + "scale must be in [1e-6, 1e3] (metres per unit)");
        }
      } else {
        throw MeshFileError(where + "unknown key '" + key + "'");
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw MeshFileError(where + error.what());
  }
  return map;
}

}  // namespace vantage::sim
