#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace vantage::sim {

// What a ground-truth surface is; every triangle of a world carries one.
enum class SurfaceClass : std::uint8_t {
  kWall,
  kFloor,
  kCeiling,
  kColumn,
  kBeam,
  kDoor,
  kWindow,
  kDuct,
  kPipe,
  kFurniture
};
inline constexpr int kSurfaceClassCount = 10;

// The groups coverage is reported for: BIMBot's structural phase, its MEP phase, and the rest.
enum class ClassGroup : std::uint8_t { kStructural, kMep, kFurniture, kDoorWindow };
inline constexpr int kClassGroupCount = 4;

std::string_view SurfaceClassName(SurfaceClass surface_class);
std::string_view ClassGroupName(ClassGroup group);
ClassGroup GroupOf(SurfaceClass surface_class);
// The class of a name as SurfaceClassName spells it; none for any other name.
std::optional<SurfaceClass> SurfaceClassFromName(std::string_view name);

}  // namespace vantage::sim
