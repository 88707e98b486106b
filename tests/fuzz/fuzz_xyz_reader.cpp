// ReadXyzText (the replay's plain-text reader: x y z [intensity] per line) on the input as a file.
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "replay/xyz_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vantage::fuzz::WriteInputFile(data, size, "input.xyz");
  try {
    vantage::replay::ReadXyzText(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
