#include "agent/state_file.hpp"

#include <fstream>
#include <stdexcept>

namespace vantage::agent {

StateFile::StateFile(std::filesystem::path path) : path_(std::move(path)) {
  std::ifstream in(path_);
  for (std::string line; std::getline(in, line);) {
    const auto equals = line.find('=');
    if (equals != std::string::npos) values_[line.substr(0, equals)] = line.substr(equals + 1);
  }
}

std::string StateFile::Get(const std::string& key, const std::string& fallback) const {
  const auto found = values_.find(key);
  return found == values_.end() ? fallback : found->second;
}

void StateFile::Set(const std::string& key, const std::string& value) { values_[key] = value; }

void StateFile::Save() const {
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
  const std::filesystem::path temporary = path_.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    for (const auto& [key, value] : values_) out << key << '=' << value << '\n';
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path_);
}

}  // namespace vantage::agent
