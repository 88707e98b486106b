#pragma once

#include <filesystem>
#include <string>

namespace vantage {

// A PEM file (a certificate, a chain, a key) as gRPC's TLS options take it. Throws std::runtime_error naming the file
// when it is missing, empty, larger than 1 MiB or not PEM, so a wrong path fails at start-up and not at the first call.
std::string ReadPemFile(const std::filesystem::path& path);

}  // namespace vantage
