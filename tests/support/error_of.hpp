#pragma once

// The message of the std::runtime_error (or subclass) a call throws, or "" when it throws none: for tests that check a
// bad input is refused with a clear reason.

#include <stdexcept>
#include <string>

namespace vantage::testing {

template <typename F>
std::string ErrorOf(F&& call) {
  try {
    call();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

}  // namespace vantage::testing
