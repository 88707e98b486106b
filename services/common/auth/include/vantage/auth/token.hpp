#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace vantage::auth {

using TokenDigest = std::array<unsigned char, 32>;  // SHA-256

TokenDigest DigestOf(std::string_view token);
// Parses 64 hex digits (a digest given in configuration instead of the token itself); nullopt if malformed.
std::optional<TokenDigest> DigestFromHex(std::string_view hex);
std::string HexOf(const TokenDigest& digest);
// Compares in time independent of where the digests differ.
bool SameDigest(const TokenDigest& a, const TokenDigest& b);

// A fresh token: 256 bits from the operating system's random source, as "vtk_" and 64 hex digits (the prefix lets
// secret scanners and people recognise one).
std::string NewToken();

// The token of an `Authorization: Bearer <token>` header (scheme case-insensitive, RFC 7235); nullopt when the header
// is absent, of another scheme, or carries an empty token.
std::optional<std::string_view> BearerTokenOf(std::string_view authorization_header);
// The header value that presents a token: "Bearer <token>".
std::string BearerAuthorization(std::string_view token);

}  // namespace vantage::auth
