#pragma once

#include <filesystem>
#include <string>

#include "mission/http/http_message.hpp"

namespace vantage::mission::http {

// The built dashboard (web/dist): "/" is index.html; any other path is a file under the root, never outside it
// (no "..", no symlink out). Vite's hashed assets are cached for good, index.html never.
class StaticFiles {
 public:
  explicit StaticFiles(std::filesystem::path root);
  HttpResponse Serve(const std::string& path) const;

 private:
  std::filesystem::path root_;  // canonical; empty if the folder does not exist
};

std::string ContentTypeOf(const std::filesystem::path& file);

}  // namespace vantage::mission::http
