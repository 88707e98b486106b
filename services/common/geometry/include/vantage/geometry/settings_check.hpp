#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

namespace vantage {

// Collects the first violation among a settings struct's fields, as one message naming the field, the value, the
// allowed range and its unit ("icp.stages[2].radius_m is nan; it must be a finite number from 0.001 to 10 m").
// Every Validate() of a settings struct uses it, so every boundary (gRPC, REST, CLI) words its refusals alike.
class SettingsCheck {
 public:
  // A finite number within [min, max].
  SettingsCheck& Range(std::string_view field, double value, double min, double max, std::string_view unit) {
    if (!error_ && !(std::isfinite(value) && value >= min && value <= max)) {
      Fail({field, " is ", Number(value), "; it must be a finite number from ", Number(min), " to ", Number(max)},
           unit);
    }
    return *this;
  }
  // A finite number above `min` (exclusive) and at most `max`.
  SettingsCheck& Above(std::string_view field, double value, double min, double max, std::string_view unit) {
    if (!error_ && !(std::isfinite(value) && value > min && value <= max)) {
      Fail({field, " is ", Number(value), "; it must be a finite number above ", Number(min), " and at most ",
            Number(max)},
           unit);
    }
    return *this;
  }
  // A count within [min, max].
  SettingsCheck& Count(std::string_view field, std::uint64_t value, std::uint64_t min, std::uint64_t max,
                       std::string_view unit) {
    if (!error_ && (value < min || value > max)) {
      Fail({field, " is ", std::to_string(value), "; it must be from ", std::to_string(min), " to ",
            std::to_string(max)},
           unit);
    }
    return *this;
  }
  // A relation between fields, worded by the caller.
  SettingsCheck& Require(bool holds, std::string_view message) {
    if (!error_ && !holds) error_ = std::string(message);
    return *this;
  }
  // The first violation of a nested struct, under its field name.
  SettingsCheck& Nested(std::string_view field, const std::optional<std::string>& nested_error) {
    if (!error_ && nested_error) error_ = std::string(field).append(".").append(*nested_error);
    return *this;
  }

  // Empty: every field is within its range.
  const std::optional<std::string>& error() const { return error_; }

 private:
  static std::string Number(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
  }
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
  void Fail(std::initializer_list<std::string_view> pieces, std::string_view unit) {
    std::string message;
    for (std::string_view piece : pieces) message.append(piece);
    if (!unit.empty()) message.append(" ").append(unit);
    error_ = std::move(message);
  }

  std::optional<std::string> error_;
};

}  // namespace vantage
