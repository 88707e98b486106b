#include "sim/worlds/thermal_side_file.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include <nlohmann/json.hpp>

#include "sim/mesh_io/mesh_file.hpp"

namespace vantage::sim {
namespace {

constexpr double kZeroCelsiusK = 273.15;

double Celsius(const nlohmann::json& value, const std::string& where) {
  if (!value.is_number()) throw MeshFileError(where + ": must be a number (°C)");
  const double celsius = value.get<double>();
  if (!std::isfinite(celsius) || celsius < -273.15 || celsius > 1000.0)
    throw MeshFileError(where + ": " + std::to_string(celsius) + " °C is not a surface temperature (-273.15..1000)");
  return celsius + kZeroCelsiusK;
}

Eigen::VectorXd Numbers(const nlohmann::json& value, std::size_t count, const std::string& where) {
  if (!value.is_array() || value.size() != count)
    throw MeshFileError(where + ": must be an array of " + std::to_string(count) + " numbers");
  Eigen::VectorXd numbers(static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>()))
      throw MeshFileError(where + ": element " + std::to_string(i) + " is not a finite number");
    numbers[static_cast<Eigen::Index>(i)] = value[i].get<double>();
  }
  return numbers;
}

ThermalPatch ParsePatch(const nlohmann::json& json, const std::string& where) {
  if (!json.is_object()) throw MeshFileError(where + ": a patch must be an object");
  ThermalPatch patch;
  bool has_centre = false, has_normal = false, has_size = false, has_delta = false;
  for (const auto& [key, value] : json.items()) {
    const std::string at = where + "." + key;
    if (key == "centre") {
      patch.centre = Numbers(value, 3, at);
      has_centre = true;
    } else if (key == "normal") {
      patch.normal = Numbers(value, 3, at);
      if (patch.normal.norm() < 1e-9) throw MeshFileError(at + ": must not be zero");
      patch.normal.normalize();
      has_normal = true;
    } else if (key == "size_m") {
      patch.size_m = Numbers(value, 2, at);
      if (!(patch.size_m.minCoeff() > 0.0)) throw MeshFileError(at + ": width and height must be positive");
      has_size = true;
    } else if (key == "delta_k") {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || std::abs(value.get<double>()) > 200.0)
        throw MeshFileError(at + ": must be a number of kelvin within ±200");
      patch.delta_k = value.get<double>();
      has_delta = true;
    } else {
      throw MeshFileError(where + ": unknown key '" + key + "' (known: centre, normal, size_m, delta_k)");
    }
  }
  if (!has_centre || !has_normal || !has_size || !has_delta)
    throw MeshFileError(where + ": a patch needs centre, normal, size_m and delta_k");
  return patch;
}

// True when `point` is within the patch's thickness of the triangle's plane and over the triangle, the triangle facing
// along the patch's normal.
bool OnTriangle(const TriangleMesh& mesh, std::size_t triangle, const ThermalPatch& patch) {
  const auto& corners = mesh.triangles[triangle];
  const Eigen::Vector3d& a = mesh.vertices[corners[0]];
  const Eigen::Vector3d ab = mesh.vertices[corners[1]] - a, ac = mesh.vertices[corners[2]] - a;
  const Eigen::Vector3d cross = ab.cross(ac);
  if (cross.norm() < 1e-12) return false;  // degenerate
  const Eigen::Vector3d normal = cross.normalized();
  if (std::abs(normal.dot(patch.normal.normalized())) < 0.9) return false;
  const Eigen::Vector3d offset = patch.centre - a;
  if (std::abs(offset.dot(normal)) > patch.thickness_m) return false;
  // Barycentric coordinates of the centre's projection, with a hair of slack for a centre on an edge.
  const double d00 = ab.dot(ab), d01 = ab.dot(ac), d11 = ac.dot(ac), d20 = offset.dot(ab), d21 = offset.dot(ac);
  const double denominator = d00 * d11 - d01 * d01;
  const double v = (d11 * d20 - d01 * d21) / denominator, w = (d00 * d21 - d01 * d20) / denominator;
  constexpr double kSlack = 1e-9;
  return v >= -kSlack && w >= -kSlack && v + w <= 1.0 + kSlack;
}

std::string Format(const Eigen::Vector3d& point) {
  std::ostringstream out;
  out << "(" << point.x() << ", " << point.y() << ", " << point.z() << ")";
  return out.str();
}

}  // namespace

void CheckPatchesLieOnSurfaces(const TriangleMesh& mesh, const std::vector<ThermalPatch>& patches,
                               const std::string& where) {
  for (std::size_t i = 0; i < patches.size(); ++i) {
    bool found = false;
    for (std::size_t t = 0; t < mesh.triangle_count() && !found; ++t) found = OnTriangle(mesh, t, patches[i]);
    if (!found) {
      throw MeshFileError(where + "thermal.patches[" + std::to_string(i) + "]: its centre " +
                          Format(patches[i].centre) +
                          " lies on no surface of the model facing along its normal (world frame, metres, after "
                          "up_axis and scale)");
    }
  }
}

MeshThermalSection ParseThermalSection(const nlohmann::json& section, const std::string& where) {
  const std::string at = where + "thermal";
  if (!section.is_object()) throw MeshFileError(at + ": must be an object");
  MeshThermalSection thermal;
  for (const auto& [key, value] : section.items()) {
    if (key == "ambient_c") {
      thermal.ambient_k = Celsius(value, at + ".ambient_c");
    } else if (key == "by_class") {
      if (!value.is_object()) throw MeshFileError(at + ".by_class: must be an object of class: °C");
      for (const auto& [name, celsius] : value.items()) {
        const auto surface_class = SurfaceClassFromName(name);
        if (!surface_class)
          throw MeshFileError(at + ".by_class: '" + name +
                              "' is not a surface class (wall, floor, ceiling, column, beam, door, window, duct, pipe, "
                              "furniture)");
        thermal.by_class_k[*surface_class] = Celsius(celsius, at + ".by_class." + name);
      }
    } else if (key == "patches") {
      if (!value.is_array()) throw MeshFileError(at + ".patches: must be an array");
      for (std::size_t i = 0; i < value.size(); ++i)
        thermal.patches.push_back(ParsePatch(value[i], at + ".patches[" + std::to_string(i) + "]"));
    } else {
      throw MeshFileError(at + ": unknown key '" + key + "' (known: ambient_c, by_class, patches)");
    }
  }
  return thermal;
}

}  // namespace vantage::sim
