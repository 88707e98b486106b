#pragma once

#include <random>
#include <string>

namespace vantage::agent {

// A random (version 4) UUID in its canonical text form.
std::string RandomUuid(std::mt19937_64& rng);

}  // namespace vantage::agent
