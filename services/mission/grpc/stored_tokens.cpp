#include "mission/grpc/stored_tokens.hpp"

#include <stdexcept>

#include <spdlog/spdlog.h>

namespace vantage::mission {

StoredTokens::StoredTokens(Store& store, StoredTokensSettings settings) : store_(store), settings_(settings) {
  if (settings_.cache_for.count() < 0 || settings_.cache_for > std::chrono::milliseconds(1000)) {
    throw std::invalid_argument("a token answer is cached from 0 to 1000 ms (a revocation must act within a second)");
  }
}

std::optional<auth::Principal> StoredTokens::Lookup(const std::string& digest_hex) const {
  const std::optional<v1::Token> token = store_.FindLiveToken(digest_hex);
  if (!token) return std::nullopt;
  const std::optional<auth::Role> role = auth::RoleFromName(token->role());
  if (!role) {
    spdlog::error("event=token_refused token={} reason=\"unknown role '{}'\"", token->token_id(), token->role());
    return std::nullopt;
  }
  return auth::Principal{.role = *role, .robot_id = token->robot_id(), .token_id = token->token_id()};
}

std::optional<auth::Principal> StoredTokens::Authenticate(std::string_view token) const {
  const std::string digest_hex = auth::HexOf(auth::DigestOf(token));
  const auto now = std::chrono::steady_clock::now();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = answers_.find(digest_hex);
    if (found != answers_.end() && found->second.until > now) return found->second.caller;
  }
  // Asked outside the lock: two callers may ask at once, which costs a query, not a wrong answer.
  std::optional<auth::Principal> caller = Lookup(digest_hex);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (answers_.size() >= settings_.max_cached_tokens) {
    std::erase_if(answers_, [now](const auto& entry) { return entry.second.until <= now; });
    if (answers_.size() >= settings_.max_cached_tokens) answers_.clear();
  }
  answers_[digest_hex] = Answer{.caller = caller, .until = now + settings_.cache_for};
  return caller;
}

}  // namespace vantage::mission
