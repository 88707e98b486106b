#pragma once

#include <string>

#include "sim/mesh_io/mesh_file.hpp"
#include "sim/worlds/mesh_class_map.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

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
