#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>
#include <unordered_map>

#include "mission/store/store.hpp"
#include "vantage/auth/authenticator.hpp"

namespace vantage::mission {

struct StoredTokensSettings {
  // How long an answer is reused before the database is asked again: the longest a revoked token keeps working.
  std::chrono::milliseconds cache_for{1000};
  std::size_t max_cached_tokens = 10000;  // a flood of made-up tokens cannot grow the cache past this
};

// The tokens of the database (created through the admin API): a presented token is looked up by its SHA-256 digest,
// refused when unknown, expired or revoked. Answers, refusals too, are cached for at most `cache_for`, so a busy
// robot does not cost a query per call and a revocation still takes effect within that time.
class StoredTokens final : public auth::Authenticator {
 public:
  explicit StoredTokens(Store& store, StoredTokensSettings settings = {});
  std::optional<auth::Principal> Authenticate(std::string_view token) const override;

 private:
  struct Answer {
    std::optional<auth::Principal> caller;
    std::chrono::steady_clock::time_point until;
  };
  std::optional<auth::Principal> Lookup(const std::string& digest_hex) const;

  Store& store_;
  StoredTokensSettings settings_;
  mutable std::mutex mutex_;                                 // guards answers_
  mutable std::unordered_map<std::string, Answer> answers_;  // by digest (hex)
};

}  // namespace vantage::mission
