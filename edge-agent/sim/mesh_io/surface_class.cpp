#include "sim/mesh_io/surface_class.hpp"

namespace vantage::sim {

std::string_view SurfaceClassName(SurfaceClass surface_class) {
  static constexpr std::array<std::string_view, kSurfaceClassCount> kNames = {
      "wall", "floor", "ceiling", "column", "beam", "door", "window", "duct", "pipe", "furniture"};
  return kNames[static_cast<int>(surface_class)];
}

std::string_view ClassGroupName(ClassGroup group) {
  static constexpr std::array<std::string_view, kClassGroupCount> kNames = {"structural", "mep", "furniture",
                                                                            "door_window"};
  return kNames[static_cast<int>(group)];
}

std::optional<SurfaceClass> SurfaceClassFromName(std::string_view name) {
  for (int i = 0; i < kSurfaceClassCount; ++i) {
    if (SurfaceClassName(static_cast<SurfaceClass>(i)) == name) return static_cast<SurfaceClass>(i);
  }
  return std::nullopt;
}

ClassGroup GroupOf(SurfaceClass surface_class) {
  switch (surface_class) {
    case SurfaceClass::kWall:
    case SurfaceClass::kFloor:
    case SurfaceClass::kCeiling:
    case SurfaceClass::kColumn:
    case SurfaceClass::kBeam:
      return ClassGroup::kStructural;
    case SurfaceClass::kDuct:
    case SurfaceClass::kPipe:
      return ClassGroup::kMep;
    case SurfaceClass::kFurniture:
      return ClassGroup::kFurniture;
    case SurfaceClass::kDoor:
    case SurfaceClass::kWindow:
      return ClassGroup::kDoorWindow;
  }
  return ClassGroup::kStructural;
}

}  // namespace vantage::sim
