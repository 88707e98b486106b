#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "sim/worlds/generated_plan.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

// A generated building (issue 16): the plan of PlanGeneratedBuilding, furnished from the same seed with columns and
// beams in the larger rooms, ducts and pipes under the ceilings (below the beams), windows with radiators in the outer
// walls, tables with chairs, shelves and clutter. The same world for the same settings and seed. Its name is
// GeneratedWorldName(seed).
World MakeGeneratedBuilding(const GeneratedBuildingSettings& settings, std::uint64_t seed);
// Furnishes a plan (drawn with the same settings); `seed` places the contents.
World BuildGeneratedBuilding(const GeneratedPlan& plan, const GeneratedBuildingSettings& settings,
                             const std::string& name, std::uint64_t seed);

// World names: "gen:SEED" is the generated building of that seed with the default settings.
std::string GeneratedWorldName(std::uint64_t seed);
// The seed of a "gen:SEED" name; none for a name without the "gen:" prefix; throws std::invalid_argument when the
// prefix is followed by anything but a decimal number that fits 64 bits.
std::optional<std::uint64_t> GeneratedWorldSeed(const std::string& name);

}  // namespace vantage::sim
