// ReadPlyData on the input as a file: headers of any format, counts and lists, truncated bodies.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "vantage/wire/ply.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("vantage_fuzz_ply_" + std::to_string(::getpid()) + ".ply")).string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    vantage::ReadPlyData(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
