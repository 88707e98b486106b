#include "mission/service_calls.hpp"

#include <cctype>
#include <set>

namespace vantage::mission {

std::vector<std::string> MissingScanIds(const grpc::Status& status, const std::vector<std::string>& missing_field,
                                        const std::vector<std::string>& candidates) {
  // Ids are matched whole, so "scan-1" is not read into "scan-10"; the message is split at anything that cannot
  // be part of an id.
  std::set<std::string> named(missing_field.begin(), missing_field.end());
  std::string token;
  for (const char c : status.error_message() + " ") {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') {
      token += c;
    } else if (!token.empty()) {
      named.insert(token);
      // A sentence may end right after an id.
      if (token.back() == '.') named.insert(token.substr(0, token.size() - 1));
      token.clear();
    }
  }
  std::vector<std::string> missing;
  for (const std::string& id : candidates) {
    if (named.contains(id)) missing.push_back(id);
  }
  return missing;
}

}  // namespace vantage::mission
