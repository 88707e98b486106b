#pragma once

#include <map>
#include <string>
#include <vector>

namespace vantage {

// One command-line option: `--name=value` or `--name value`, falling back to the environment variable, then the
// default. Every service documents its options through `--help`.
struct FlagSpec {
  std::string name;
  std::string default_value;
  std::string help;
  std::string env;  // e.g. "VANTAGE_LISTEN"; empty: none
};

class Flags {
 public:
  // Parses argv; prints usage and exits 0 on --help, prints the error and exits 2 on an unknown option or a
  // stray argument.
  Flags(int argc, char** argv, std::string program_summary, std::vector<FlagSpec> specs);

  const std::string& Get(const std::string& name) const;
  // A value that is not wholly a number of the type (trailing text, out of the type's range, NaN or Inf) is the
  // user's mistake, not the program's: it prints which flag and value and exits 2, never throws.
  double GetDouble(const std::string& name) const;
  long GetInt(const std::string& name) const;
  bool GetBool(const std::string& name) const;

 private:
  std::vector<FlagSpec> specs_;
  std::map<std::string, std::string> values_;
};

}  // namespace vantage
