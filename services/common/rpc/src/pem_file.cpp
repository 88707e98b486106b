#include "vantage/rpc/pem_file.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

namespace vantage {

std::string ReadPemFile(const std::filesystem::path& path) {
  constexpr std::uintmax_t kMaxBytes = 1 << 20;
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw std::runtime_error("cannot read the TLS file " + path.string() + ": " + error.message());
  if (size == 0 || size > kMaxBytes) {
    throw std::runtime_error("the TLS file " + path.string() + " holds " + std::to_string(size) +
                             " bytes; a PEM file holds 1 byte to 1 MiB");
  }
  std::ifstream in(path, std::ios::binary);
  std::string pem((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (pem.size() != size) throw std::runtime_error("cannot read the TLS file " + path.string());
  if (pem.find("-----BEGIN ") == std::string::npos) {
    throw std::runtime_error("the TLS file " + path.string() + " is not PEM (no -----BEGIN line)");
  }
  return pem;
}

}  // namespace vantage
