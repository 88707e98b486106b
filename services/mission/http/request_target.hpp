#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "mission/http/http_message.hpp"

namespace vantage::mission::http {

// The value of one hexadecimal digit (either case), or -1 if `c` is none.
int HexDigit(char c);
// Percent-decoding of a URL path or query part; nullopt for a malformed escape or a NUL byte.
std::optional<std::string> PercentDecode(std::string_view text, bool plus_is_space);
// Splits a request target into the decoded path and query parameters; nullopt if malformed.
std::optional<HttpRequest> ParseTarget(std::string_view target);

}  // namespace vantage::mission::http
