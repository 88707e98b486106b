#pragma once

#include <map>
#include <optional>
#include <string>

#include "sim/mesh_io/mesh_file.hpp"
#include "sim/worlds/thermal_side_file.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

// How the names in a mesh file map to classes and temperatures: the optional JSON side file `<mesh file>.json`,
//   {"classes": {"Basic Wall": "wall", "M_Duct": "duct"}, "temperatures_k": {"Glazing": 283.0},
//    "default_class": "wall", "default_temperature_k": 293.15, "up_axis": "y", "scale": 0.001}
// A triangle's class is the one its material's name maps to, else its group's, else the first class keyword found in
// either name (door, window, duct, pipe, column, beam, ceiling, floor, furniture words, wall), else `default_class`,
// else a guess from its normal (nearly horizontal: floor in the lower half of the model, ceiling in the upper; else
// wall).
struct MeshClassMap {
  std::map<std::string, SurfaceClass> classes;
  std::map<std::string, double> temperatures_k;
  std::optional<SurfaceClass> default_class;
  double default_temperature_k = 293.15;
  bool y_up = false;           // many modelling tools write y up; worlds are z up
  double scale = 1.0;          // to metres
  MeshThermalSection thermal;  // the side file's "thermal" section
};

// Throws MeshFileError naming the file (and JSON's error position) on a bad side file.
MeshClassMap ReadMeshClassMap(const std::string& json_path);

struct MeshWorldSettings {
  double floor_resolution_m = 0.02;
  double clearance_height_m = 1.8;   // free floor has nothing above it up to this height
  double horizontal_normal_z = 0.9;  // |n_z| above which a triangle counts as horizontal
};

// A world from a mesh: classes and temperatures from the map, free floor where the first surface above the ground is
// floor with nothing over it up to the clearance height, the start on the reachable free floor nearest its centre.
World MeshWorld(const std::string& name, NamedMesh mesh, const MeshClassMap& map,
                const MeshWorldSettings& settings = {});
// Reads the mesh and its side file if there is one.
World LoadMeshWorld(const std::string& path, const MeshWorldSettings& settings = {});

}  // namespace vantage::sim
