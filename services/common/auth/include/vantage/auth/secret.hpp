#pragma once

#include <filesystem>
#include <string>

namespace vantage::auth {

// A secret (a token, a password) from a file, so that it never appears on a command line `ps` shows: the file's
// content without trailing white space. Throws std::runtime_error naming the file when it is missing, empty or larger
// than 4 KiB.
std::string ReadSecretFile(const std::filesystem::path& path);

}  // namespace vantage::auth
