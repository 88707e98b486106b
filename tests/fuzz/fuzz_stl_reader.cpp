// ReadStl on the input as a file: ascii solids and binary files whose triangle count does not match their size.
// Its documented error is MeshFileError.
#include "fuzz_input_file.hpp"
#include "sim/mesh_io/mesh_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vantage::fuzz::WriteInputFile(data, size, "input.stl");
  try {
    vantage::sim::ReadStl(path);
  } catch (const vantage::sim::MeshFileError&) {
  }
  return 0;
}
