// ReadObj (the mesh worlds' Wavefront OBJ reader) on the input as a file: any index form, negative and out-of-range
// indices, groups and materials. Its documented error is MeshFileError.
#include "fuzz_input_file.hpp"
#include "sim/mesh_io/mesh_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vantage::fuzz::WriteInputFile(data, size, "input.obj");
  try {
    vantage::sim::ReadObj(path);
  } catch (const vantage::sim::MeshFileError&) {
  }
  return 0;
}
