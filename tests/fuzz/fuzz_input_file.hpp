#pragma once

// For readers that take a path: the fuzzer's input written to a file of this process's own under the system's
// temporary folder (the extension chooses the reader where a path's extension does).
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace vantage::fuzz {

inline std::string WriteInputFile(const std::uint8_t* data, std::size_t size, const std::string& name_and_extension) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vantage_fuzz_" + std::to_string(::getpid()) + "_" + name_and_extension))
                               .string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace vantage::fuzz
