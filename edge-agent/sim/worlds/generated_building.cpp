#include "sim/worlds/generated_building.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "sim/worlds/building.hpp"

namespace vantage::sim {
namespace {

bool OnOutline(const PlanRect& rect, Side side, const PlanRect& outline) {
  constexpr double kTolerance = 1e-9;
  switch (side) {
    case Side::kMinX:
      return std::abs(rect.min_x - outline.min_x) < kTolerance;
    case Side::kMaxX:
      return std::abs(rect.max_x - outline.max_x) < kTolerance;
    case Side::kMinY:
      return std::abs(rect.min_y - outline.min_y) < kTolerance;
    case Side::kMaxY:
      return std::abs(rect.max_y - outline.max_y) < kTolerance;
  }
  return false;
}

double SideLength(const PlanRect& rect, Side side) {
  return side == Side::kMinY || side == Side::kMaxY ? rect.max_x - rect.min_x : rect.max_y - rect.min_y;
}

// Windows spread along an outer wall, each above a radiator.
void AddWindows(BuildingBuilder& b, int rect, Side side, double length_m) {
  const int count = static_cast<int>(std::floor(length_m / 3.5));
  for (int k = 0; k < count; ++k) {
    const double width = std::min(b.Uniform(1.0, 1.8), length_m / count - 0.8);
    const double offset = (k + 0.5) * length_m / count - width / 2;
    b.AddWindow(rect, side, offset, width);
    b.AddRadiator(rect, side, offset + 0.1, width - 0.2);
  }
}

// Columns on a grid with beams over the column rows; else, in some rooms, one beam across the middle. Returns the
// depth of the deepest beam (0 without beams), for the MEP to run below them.
double AddStructure(BuildingBuilder& b, int rect, const GeneratedBuildingSettings& s, double column_side_m) {
  const PlanRect& r = b.room(rect);
  const double width = r.max_x - r.min_x, depth = r.max_y - r.min_y;
  const double beam_depth = b.Uniform(0.3, 0.55), beam_width = b.Uniform(0.25, 0.4);
  if (width >= s.min_column_room_m && depth >= s.min_column_room_m) {
    const int along = std::max(1, static_cast<int>(std::lround(width / s.column_spacing_m)));
    const int across = std::max(1, static_cast<int>(std::lround(depth / s.column_spacing_m)));
    for (int j = 0; j < across; ++j) {
      const double y = r.min_y + depth * (j + 0.5) / across;
      for (int k = 0; k < along; ++k) b.AddColumn(r.min_x + width * (k + 0.5) / along, y, column_side_m);
      b.AddBeam(rect, Axis::kX, y, beam_width, beam_depth);
    }
    return beam_depth;
  }
  if (b.Uniform(0, 1) < 0.5) {
    if (width >= depth) {
      b.AddBeam(rect, Axis::kY, (r.min_x + r.max_x) / 2, beam_width, beam_depth);
    } else {
      b.AddBeam(rect, Axis::kX, (r.min_y + r.max_y) / 2, beam_width, beam_depth);
    }
    return beam_depth;
  }
  return 0.0;
}

// A duct along the room's long axis and pipes, under the ceiling and below any beam: the pipes highest, the duct
// below them, so crossing runs never cut into each other.
void AddMep(BuildingBuilder& b, int rect, double beam_depth_m, bool always) {
  const PlanRect& r = b.room(rect);
  const double height = b.room_height_m(rect);
  const double top = height - std::max(beam_depth_m + 0.05, 0.1);
  const bool along_x = r.max_x - r.min_x >= r.max_y - r.min_y;
  const Axis along = along_x ? Axis::kX : Axis::kY;
  const double across_lo = along_x ? r.min_y : r.min_x, across_hi = along_x ? r.max_y : r.max_x;
  constexpr double kMaxPipeRadius = 0.07;
  const double duct_top = top - 2 * kMaxPipeRadius - 0.05;
  const BuildingSettings& settings = b.settings();
  const double duct_bottom_min = settings.door_height_m + 0.1;
  if ((always || b.Uniform(0, 1) < 0.6) && duct_top - duct_bottom_min >= 0.15) {
    const double width = b.Uniform(0.4, 0.8), thickness = std::min(b.Uniform(0.25, 0.45), duct_top - duct_bottom_min);
    const double margin = 0.3 + width / 2;
    if (across_hi - across_lo > 2 * margin) {
      b.AddDuct(rect, along, b.Uniform(across_lo + margin, across_hi - margin), width, duct_top - thickness, duct_top);
    }
  }
  const int pipes = always ? 2 : static_cast<int>(std::floor(b.Uniform(0, 3.99)));
  for (int i = 0; i < pipes; ++i) {
    const double radius = b.Uniform(0.03, kMaxPipeRadius);
    // Half of the pipes cross the room, so the MEP is seen from more than one side.
    const bool crossing = !always && i % 2 == 1;
    const Axis pipe_axis = crossing ? (along_x ? Axis::kY : Axis::kX) : along;
    const bool pipe_along_x = pipe_axis == Axis::kX;
    const double lo = pipe_along_x ? r.min_y : r.min_x, hi = pipe_along_x ? r.max_y : r.max_x;
    if (hi - lo < 1.0) continue;
    const double temperature_k = b.Uniform(0, 1) < 0.5 ? b.Uniform(310.0, 335.0) : b.Uniform(283.0, 290.0);
    b.AddPipe(rect, pipe_axis, b.Uniform(lo + 0.3, hi - 0.3), top - radius, radius, temperature_k);
  }
}

// Furniture and clutter, as many as the room holds up to a count set by its area; where no spot is left, fewer.
void AddFurniture(BuildingBuilder& b, int rect) {
  const double area = b.room(rect).Area();
  const double k = b.settings().furniture_k;
  // The base, turned any way (a 0.7 m square), passes between any two objects and between an object and a wall, so
  // no object shuts off part of a narrow room.
  constexpr double kWallGap = 0.8, kGap = 0.9;
  try {
    for (int i = 0; i < std::min(6, static_cast<int>(area / 20)); ++i) {
      const PlanRect spot = b.Place(rect, 1.6, 1.45, kWallGap, kGap);
      b.AddTable({spot.min_x, spot.min_y, spot.max_x, spot.min_y + 0.8}, 0.75);
      for (double x : {spot.min_x + 0.4, spot.max_x - 0.4}) b.AddChair(x, spot.max_y - 0.25, Side::kMaxY);
    }
  } catch (const std::logic_error&) {
  }
  try {
    for (int i = 0; i < 1 + static_cast<int>(area / 30); ++i) {
      const bool along_x = b.Uniform(0, 1) < 0.5;
      const double long_side = b.Uniform(0.8, 2.0), short_side = b.Uniform(0.4, 0.6);
      const PlanRect shelf =
          b.Place(rect, along_x ? long_side : short_side, along_x ? short_side : long_side, kWallGap, kGap);
      b.AddSolid({shelf.min_x, shelf.min_y, 0.0}, {shelf.max_x, shelf.max_y, b.Uniform(1.6, 2.1)},
                 SurfaceClass::kFurniture, k);
    }
  } catch (const std::logic_error&) {
  }
  try {
    for (int i = 0; i < 1 + static_cast<int>(area / 25); ++i) {
      const PlanRect crate = b.Place(rect, b.Uniform(0.3, 0.8), b.Uniform(0.3, 0.8), kWallGap, kGap);
      b.AddSolid({crate.min_x, crate.min_y, 0.0}, {crate.max_x, crate.max_y, b.Uniform(0.3, 1.0)},
                 SurfaceClass::kFurniture, k);
    }
  } catch (const std::logic_error&) {
  }
}

}  // namespace

World BuildGeneratedBuilding(const GeneratedPlan& plan, const GeneratedBuildingSettings& settings,
                             const std::string& name, std::uint64_t seed) {
  const bool consistent =
      !plan.rects.empty() && plan.rect_room.size() == plan.rects.size() &&
      std::all_of(plan.rect_room.begin(), plan.rect_room.end(),
                  [&](int room) { return room >= 0 && static_cast<std::size_t>(room) < plan.rooms.size(); }) &&
      std::all_of(plan.doors.begin(), plan.doors.end(), [&](const PlanDoor& d) {
        return d.rect >= 0 && static_cast<std::size_t>(d.rect) < plan.rects.size();
      });
  if (!consistent) throw std::invalid_argument(name + ": the plan's rooms, rectangles and doors do not match");
  // Columns reach the top of the building; in the lower rooms the ceiling slab hides what is above their ceiling.
  BuildingBuilder b(name, seed, {.height_m = plan.MaxHeightM(), .wall_thickness_m = plan.wall_thickness_m});
  PlanRect outline = plan.rects.front();
  for (std::size_t i = 0; i < plan.rects.size(); ++i) {
    const PlanRect& r = plan.rects[i];
    b.AddRoom(r, plan.rooms[static_cast<std::size_t>(plan.rect_room[i])].height_m);
    outline = {std::min(outline.min_x, r.min_x), std::min(outline.min_y, r.min_y), std::max(outline.max_x, r.max_x),
               std::max(outline.max_y, r.max_y)};
  }
  b.SetStart(plan.start);
  for (const PlanDoor& door : plan.doors) b.AddDoor(door.rect, door.side, door.offset_m, door.open, door.width_m);

  const double column_side = b.Uniform(0.35, 0.5);
  for (std::size_t i = 0; i < plan.rects.size(); ++i) {
    const int rect = static_cast<int>(i);
    const bool corridor = plan.rooms[static_cast<std::size_t>(plan.rect_room[i])].corridor;
    if (!corridor) {
      for (Side side : {Side::kMinX, Side::kMaxX, Side::kMinY, Side::kMaxY}) {
        if (OnOutline(plan.rects[i], side, outline)) AddWindows(b, rect, side, SideLength(plan.rects[i], side));
      }
    }
    const double beam_depth = corridor ? 0.0 : AddStructure(b, rect, settings, column_side);
    AddMep(b, rect, beam_depth, /*always=*/corridor);
  }
  // Furniture last, so it keeps clear of every door approach, column and radiator.
  for (std::size_t i = 0; i < plan.rects.size(); ++i) {
    if (!plan.rooms[static_cast<std::size_t>(plan.rect_room[i])].corridor) AddFurniture(b, static_cast<int>(i));
  }
  return b.Build();
}

World MakeGeneratedBuilding(const GeneratedBuildingSettings& settings, std::uint64_t seed) {
  return BuildGeneratedBuilding(PlanGeneratedBuilding(settings, seed), settings, GeneratedWorldName(seed), seed);
}

std::string GeneratedWorldName(std::uint64_t seed) { return "gen:" + std::to_string(seed); }

std::optional<std::uint64_t> GeneratedWorldSeed(const std::string& name) {
  const std::string prefix = "gen:";
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string digits = name.substr(prefix.size());
  const bool all_digits = !digits.empty() && digits.size() <= 20 &&
                          std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); });
  if (all_digits) {
    try {
      return std::stoull(digits);
    } catch (const std::out_of_range&) {
    }
  }
  throw std::invalid_argument("generated world '" + name + "': expected gen:SEED with SEED a decimal number < 2^64");
}

}  // namespace vantage::sim
