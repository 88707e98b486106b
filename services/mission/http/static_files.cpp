#include "mission/http/static_files.hpp"

#include <fstream>
#include <sstream>

#include "mission/http/json_error.hpp"

namespace vantage::mission::http {

StaticFiles::StaticFiles(std::filesystem::path root) {
  std::error_code error;
  root_ = std::filesystem::canonical(root, error);
  if (error) root_.clear();
}

std::string ContentTypeOf(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".html") return "text/html; charset=utf-8";
  if (extension == ".js" || extension == ".mjs") return "text/javascript; charset=utf-8";
  if (extension == ".css") return "text/css; charset=utf-8";
  if (extension == ".json" || extension == ".map") return "application/json";
  if (extension == ".svg") return "image/svg+xml";
  if (extension == ".png") return "image/png";
  if (extension == ".ico") return "image/x-icon";
  if (extension == ".wasm") return "application/wasm";
  if (extension == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

HttpResponse StaticFiles::Serve(const std::string& path) const {
  if (root_.empty()) {
    return ErrorResponse(404, "NOT_FOUND", "the dashboard is not built (make web builds web/dist)");
  }
  const std::string relative = path == "/" || path.empty() ? "index.html" : path.substr(1);
  if (relative.find("..") != std::string::npos || relative.find('\0') != std::string::npos) {
    return ErrorResponse(404, "NOT_FOUND", "no file at " + path);
  }
  std::error_code error;
  const std::filesystem::path file = std::filesystem::canonical(root_ / relative, error);
  const auto [mismatch, unused] = std::mismatch(root_.begin(), root_.end(), file.begin(), file.end());
  if (error || mismatch != root_.end() || !std::filesystem::is_regular_file(file, error)) {
    return ErrorResponse(404, "NOT_FOUND", "no file at " + path);
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  HttpResponse response;
  response.content_type = ContentTypeOf(file);
  response.body = content.str();
  const bool hashed_asset = relative.rfind("assets/", 0) == 0;
  response.headers.emplace_back("Cache-Control", hashed_asset ? "public, max-age=31536000, immutable" : "no-cache");
  return response;
}

}  // namespace vantage::mission::http
