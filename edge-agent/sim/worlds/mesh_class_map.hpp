#pragma once

#include <map>
#include <optional>
#include <string>

#include "sim/mesh_io/mesh_file.hpp"
#include "sim/mesh_io/surface_class.hpp"
#include "sim/worlds/thermal_side_file.hpp"

namespace vantage::sim {

// How the names in a mesh file map to classes and temperatures: the optional JSON side file `<mesh file>.json`,
//   {"classes": {"Basic Wall": "wall", "M_Duct": "duct"}, "temperatures_k": {"Glazing": 283.0},
//    "default_class": "wall", "default_temperature_k": 293.15, "up_axis": "y", "scale": 0.001}
// A triangle's class is the one its material's name maps to, else its group's, else the first class keyword found in
// either name (door, window, duct, pipe, column, beam, ceiling, floor, furniture words, wall), else `default_class`,
// else a guess from its normal (nearly horizontal: floor in the lower half of the model, ceiling in the upper; else
// wall).
// What a side file may say: temperatures a building's surfaces can have (-100 °C to 400 °C, wide of frost and of a
// boiler's flue), and scales from micrometre to kilometre units.
constexpr double kMinSideFileTemperatureK = 173.15;
constexpr double kMaxSideFileTemperatureK = 673.15;
constexpr double kMinSideFileScale = 1e-6;
constexpr double kMaxSideFileScale = 1e3;

struct MeshClassMap {
  std::map<std::string, SurfaceClass> classes;
  std::map<std::string, double> temperatures_k;
  std::optional<SurfaceClass> default_class;
  double default_temperature_k = 293.15;
  bool y_up = false;           // many modelling tools write y up; worlds are z up
  double scale = 1.0;          // to metres
  MeshThermalSection thermal;  // the side file's "thermal" section
};

// Throws MeshFileError naming the file (and JSON's error position) on a bad side file, and on a temperature outside
// [kMinSideFileTemperatureK, kMaxSideFileTemperatureK] or a scale outside [kMinSideFileScale, kMaxSideFileScale].
MeshClassMap ReadMeshClassMap(const std::string& json_path);

}  // namespace vantage::sim
