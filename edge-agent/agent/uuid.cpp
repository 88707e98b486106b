#include "agent/uuid.hpp"

#include <boost/uuid/random_generator.hpp>
#include <boost/uuid/uuid_io.hpp>

namespace vantage::agent {

std::string RandomUuid(std::mt19937_64& rng) {
  // Boost sets the version and variant bits; the caller's engine keeps the ids reproducible in tests.
  boost::uuids::basic_random_generator<std::mt19937_64> generate(rng);
  return boost::uuids::to_string(generate());
}

}  // namespace vantage::agent
