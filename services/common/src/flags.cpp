#include "vantage/common/flags.hpp"

#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace vantage {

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
      std::cerr << "unexpected argument '" << arg << "'; see --help\n";
      std::exit(2);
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
      std::cerr << "unknown option --" << arg << "; see --help\n";
      std::exit(2);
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
  try {
    return std::stod(Get(name));
  } catch (const std::invalid_argument&) {
    std::cerr << "--" << name << " must be a number, got '" << Get(name) << "'\n";
    std::exit(2);
  }
}

long Flags::GetInt(const std::string& name) const {
  try {
    return std::stol(Get(name));
  } catch (const std::invalid_argument&) {
    std::cerr << "--" << name << " must be an integer, got '" << Get(name) << "'\n";
    std::exit(2);
  }
}

bool Flags::GetBool(const std::string& name) const {
  const std::string& value = Get(name);
  return value == "1" || value == "true" || value == "yes" || value == "on";
}

}  // namespace vantage
