#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vantage/rpc/flags.hpp"

namespace vantage {
namespace {

const std::vector<FlagSpec> kSpecs = {
    FlagSpec{"max-missions", "16", "mission caches kept", ""},
    FlagSpec{"crop-radius-m", "20", "crop radius", ""},
    FlagSpec{"listen", "127.0.0.1:50061", "address", "VANTAGE_FLAGS_TEST_LISTEN"},
};

// Flags reads a mutable argv, as main() receives it.
Flags Parse(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "flags_test");
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  return Flags(static_cast<int>(argv.size()), argv.data(), "flags_test", kSpecs);
}

TEST(Flags, ReadsBothSpellingsDefaultsAndTheEnvironment) {
  setenv("VANTAGE_FLAGS_TEST_LISTEN", "0.0.0.0:1", 1);
  const Flags flags = Parse({"--max-missions=3", "--crop-radius-m", "12.5"});
  EXPECT_EQ(flags.GetInt("max-missions"), 3);
  EXPECT_DOUBLE_EQ(flags.GetDouble("crop-radius-m"), 12.5);
  EXPECT_EQ(flags.Get("listen"), "0.0.0.0:1");
  unsetenv("VANTAGE_FLAGS_TEST_LISTEN");
  EXPECT_EQ(Parse({}).GetInt("max-missions"), 16);
  EXPECT_EQ(Parse({"--max-missions=+7"}).GetInt("max-missions"), 7);
  EXPECT_EQ(Parse({"--max-missions", "-2"}).GetInt("max-missions"), -2);
  EXPECT_DOUBLE_EQ(Parse({"--crop-radius-m=1e1"}).GetDouble("crop-radius-m"), 10.0);
}

// Each mistake ends the process with exit code 2 and a message naming the flag and the value, never an uncaught
// exception (std::stol threw std::out_of_range on the out-of-range integer: terminate, exit code 134).
TEST(FlagsDeathTest, AnOutOfRangeIntegerIsAClearErrorNotATerminate) {
  EXPECT_EXIT(Parse({"--max-missions=99999999999999999999999"}).GetInt("max-missions"), testing::ExitedWithCode(2),
              "--max-missions must be an integer within .*, got '99999999999999999999999'");
}

TEST(FlagsDeathTest, AnOutOfRangeNumberIsAClearErrorNotATerminate) {
  EXPECT_EXIT(Parse({"--crop-radius-m=1e999"}).GetDouble("crop-radius-m"), testing::ExitedWithCode(2),
              "--crop-radius-m must be a finite number, got '1e999'");
}

TEST(FlagsDeathTest, TextAfterTheNumberIsRefused) {
  EXPECT_EXIT(Parse({"--max-missions=12abc"}).GetInt("max-missions"), testing::ExitedWithCode(2),
              "--max-missions must be an integer");
  EXPECT_EXIT(Parse({"--max-missions=2.5"}).GetInt("max-missions"), testing::ExitedWithCode(2),
              "--max-missions must be an integer");
  EXPECT_EXIT(Parse({"--crop-radius-m=5m"}).GetDouble("crop-radius-m"), testing::ExitedWithCode(2),
              "--crop-radius-m must be a finite number, got '5m'");
  EXPECT_EXIT(Parse({"--crop-radius-m="}).GetDouble("crop-radius-m"), testing::ExitedWithCode(2),
              "--crop-radius-m must be a finite number, got ''");
  EXPECT_EXIT(Parse({"--max-missions=+-3"}).GetInt("max-missions"), testing::ExitedWithCode(2),
              "--max-missions must be an integer");
}

TEST(FlagsDeathTest, NotANumberIsRefused) {
  EXPECT_EXIT(Parse({"--crop-radius-m=nan"}).GetDouble("crop-radius-m"), testing::ExitedWithCode(2),
              "--crop-radius-m must be a finite number, got 'nan'");
  EXPECT_EXIT(Parse({"--crop-radius-m=inf"}).GetDouble("crop-radius-m"), testing::ExitedWithCode(2),
              "--crop-radius-m must be a finite number, got 'inf'");
}

TEST(FlagsDeathTest, AnUnknownFlagOrAStrayArgumentIsAClearError) {
  EXPECT_EXIT(Parse({"--max-mission=3"}), testing::ExitedWithCode(2), "unknown option --max-mission; see --help");
  EXPECT_EXIT(Parse({"stray"}), testing::ExitedWithCode(2), "unexpected argument 'stray'; see --help");
}

TEST(FlagsDeathTest, HelpPrintsEveryOptionAndExitsZero) {
  EXPECT_EXIT(Parse({"--help"}), testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace vantage
