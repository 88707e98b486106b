#pragma once

#include <stdexcept>

// What the store throws, so that its callers (the gRPC and HTTP adapters, the orchestrator) never see the database
// library: the store translates pqxx's exceptions into these.
namespace vantage::mission::store {

// The store refused a write because the data no longer fits what the database says (wrong state, wrong sequence,
// a header that contradicts the stored one). The API answers it with FAILED_PRECONDITION.
struct Conflict : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The data itself is inconsistent (e.g. the chunks' points do not add up to the header's count): INVALID_ARGUMENT.
struct Invalid : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Another transaction committed the same row first (a unique key was taken meanwhile): asking again sees it. ABORTED.
struct Concurrent : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The database cannot be reached, even after reconnecting; nothing was written. UNAVAILABLE.
struct Unavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace vantage::mission::store
