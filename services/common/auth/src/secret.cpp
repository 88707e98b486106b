#include "vantage/auth/secret.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace vantage::auth {
namespace {

void CutTrailingWhiteSpace(std::string& text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ' || text.back() == '\t')) {
    text.pop_back();
  }
}

}  // namespace

std::string ReadSecretFile(const std::filesystem::path& path) {
  constexpr std::uintmax_t kMaxBytes = 4096;
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw std::runtime_error("cannot read the secret file " + path.string() + ": " + error.message());
  if (size > kMaxBytes) {
    throw std::runtime_error("the secret file " + path.string() + " holds " + std::to_string(size) +
                             " bytes; a secret is at most 4096");
  }
  std::ifstream in(path, std::ios::binary);
  std::string secret((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw std::runtime_error("cannot read the secret file " + path.string());
  CutTrailingWhiteSpace(secret);
  if (secret.empty()) throw std::runtime_error("the secret file " + path.string() + " is empty");
  return secret;
}

std::string SecretFromFileOrEnvironment(const std::filesystem::path& file, const char* variable) {
  if (!file.empty()) return ReadSecretFile(file);
  const char* value = std::getenv(variable);
  std::string secret = value == nullptr ? std::string() : std::string(value);
  CutTrailingWhiteSpace(secret);
  return secret;
}

}  // namespace vantage::auth
