// ReadPlyData on the input as a file: headers of any format, counts and lists, truncated bodies.
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "vantage/wire/ply.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vantage::fuzz::WriteInputFile(data, size, "input.ply");
  try {
    vantage::ReadPlyData(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
