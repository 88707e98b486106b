#pragma once

#include <filesystem>
#include <string>

namespace vantage::auth {

// A secret (a token, a password) from a file, so that it never appears on a command line `ps` shows: the file's
// content without trailing white space. Throws std::runtime_error naming the file when it is missing, empty or larger
// than 4 KiB.
std::string ReadSecretFile(const std::filesystem::path& path);

// A secret from `file` when one is named, else from the environment variable `variable` (trailing white space cut),
// else "" (none configured). The two places a secret may come from that `ps` does not show.
std::string SecretFromFileOrEnvironment(const std::filesystem::path& file, const char* variable);

}  // namespace vantage::auth
