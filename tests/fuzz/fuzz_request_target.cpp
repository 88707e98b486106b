// ParseTarget on the input as an HTTP request target: paths, percent escapes, query strings.
#include <string_view>

#include "mission/http/request_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view target(reinterpret_cast<const char*>(data), size);
  vantage::mission::http::ParseTarget(target);
  vantage::mission::http::PercentDecode(target, true);
  return 0;
}
