#pragma once

#include <array>
#include <cstdint>

namespace vantage::sim {

// The generated buildings development and evaluation use (issue 16), as world names `gen:SEED`. Fixed here before any
// planner parameter was tuned on generated buildings, and not to be changed afterwards:
// - training: parameters may be chosen, and figures looked at, on these;
// - held-out: only for reporting. No parameter may be chosen on the held-out set, and a figure measured on it must not
//   lead to a change that is then measured on it again; a new held-out set needs new seeds, fixed in a new commit
//   before it is looked at.
inline constexpr std::array<std::uint64_t, 10> kGeneratedTrainingSeeds = {101, 102, 103, 104, 105,
                                                                          106, 107, 108, 109, 110};
inline constexpr std::array<std::uint64_t, 10> kGeneratedHeldOutSeeds = {9001, 9002, 9003, 9004, 9005,
                                                                         9006, 9007, 9008, 9009, 9010};

}  // namespace vantage::sim
