#include "vantage/rpc/flags.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace vantage {
namespace {

[[noreturn]] void FailWith(const std::string& message) {
  std::cerr << message << "; see --help\n";
  std::exit(2);
}

// The whole text, and nothing else, as a number of the type: std::stod and std::stol stop at the first character
// they cannot read ("5m" reads 5) and throw on a value out of range.
template <class Number>
bool ParseWhole(const std::string& text, Number& value) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') {
    ++first;
    if (first != last && *first == '-') return false;
  }
  const auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last && first != last;
}

}  // namespace

Flags::Flags(int argc, char** argv, std::string program_summary, std::vector<FlagSpec> specs)
    : specs_(std::move(specs)) {
  for (const FlagSpec& spec : specs_) {
    const char* from_env = spec.env.empty() ? nullptr : std::getenv(spec.env.c_str());
    values_[spec.name] = from_env ? from_env : spec.default_value;
  }
  auto usage = [&](std::ostream& out) {
    out << program_summary << "\n\nOptions:\n";
    for (const FlagSpec& spec : specs_) {
      out << "  --" << spec.name << "=VALUE\n      " << spec.help << " (default: \"" << spec.default_value << "\"";
      if (!spec.env.empty()) out << "; environment: " << spec.env;
      out << ")\n";
    }
    out << "  --help\n      Show this help.\n";
  };
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      usage(std::cout);
      std::exit(0);
    }
    if (arg.rfind("--", 0) != 0) {
      FailWith("unexpected argument '" + arg + "'");
    }
    arg = arg.substr(2);
    std::string value;
    const auto equals = arg.find('=');
    if (equals != std::string::npos) {
      value = arg.substr(equals + 1);
      arg = arg.substr(0, equals);
    } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
      value = argv[++i];
    } else {
      value = "true";
    }
    if (!values_.contains(arg)) {
      FailWith("unknown option --" + arg);
    }
    values_[arg] = value;
  }
}

const std::string& Flags::Get(const std::string& name) const {
  const auto found = values_.find(name);
  if (found == values_.end()) throw std::logic_error("flag --" + name + " was never declared");
  return found->second;
}

double Flags::GetDouble(const std::string& name) const {
  const std::string& text = Get(name);
  double value = 0.0;
  if (!ParseWhole(text, value) || !std::isfinite(value)) {
    FailWith("--" + name + " must be a finite number, got '" + text + "'");
  }
  return value;
}

long Flags::GetInt(const std::string& name) const {
  const std::string& text = Get(name);
  long value = 0;
  if (!ParseWhole(text, value)) {
    FailWith("--" + name + " must be an integer within " + std::to_string(std::numeric_limits<long>::min()) + ".." +
             std::to_string(std::numeric_limits<long>::max()) + ", got '" + text + "'");
  }
  return value;
}

bool Flags::GetBool(const std::string& name) const {
  const std::string& value = Get(name);
  return value == "1" || value == "true" || value == "yes" || value == "on";
}

}  // namespace vantage
