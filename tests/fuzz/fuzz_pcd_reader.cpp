// ReadPcd (the replay's PCD reader) on the input as a file: ascii, binary and binary_compressed bodies, headers whose
// counts do not match the bytes. Its documented error is std::runtime_error (PCL's exceptions derive from it).
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "replay/pcd.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vantage::fuzz::WriteInputFile(data, size, "input.pcd");
  try {
    vantage::replay::ReadPcd(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
