#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/mesh_io/surface_class.hpp"
#include "sim/worlds/thermal_field.hpp"

namespace vantage::sim {

// The "thermal" section of a mesh world's side file, so a thermal case is planted without code:
//   "thermal": {"ambient_c": 20.0, "by_class": {"wall": 19.0, "duct": 35.0},
//               "patches": [{"centre": [x, y, z], "normal": [nx, ny, nz], "size_m": [w, h], "delta_k": -4.0}]}
// Temperatures in °C; a triangle's base temperature is its label's `temperatures_k` if the file gives one, else its
// class's `by_class`, else `ambient_c`, else `default_temperature_k`. Patches: see ThermalPatch (world frame).
struct MeshThermalSection {
  std::optional<double> ambient_k;
  std::map<SurfaceClass, double> by_class_k;
  std::vector<ThermalPatch> patches;
};

// Throws MeshFileError with `where` and the key at fault (e.g. "thermal.patches[1].size_m: ...").
MeshThermalSection ParseThermalSection(const nlohmann::json& section, const std::string& where);

// A patch whose centre is on no triangle facing along its normal would silently change nothing (a typo in a
// coordinate, a normal along the wall); throws MeshFileError with `where` and the patch's index for the first such.
void CheckPatchesLieOnSurfaces(const TriangleMesh& mesh, const std::vector<ThermalPatch>& patches,
                               const std::string& where);

}  // namespace vantage::sim
