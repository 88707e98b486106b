// ReadMeshClassMap (a mesh world's JSON side file: classes, temperatures, axes, scale, the thermal section) on the
// input as a file. Its documented error is MeshFileError, JSON's own errors included.
#include "fuzz_input_file.hpp"
#include "sim/worlds/mesh_class_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vantage::fuzz::WriteInputFile(data, size, "input.obj.json");
  try {
    vantage::sim::ReadMeshClassMap(path);
  } catch (const vantage::sim::MeshFileError&) {
  }
  return 0;
}
