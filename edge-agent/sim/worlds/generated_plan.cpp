#include "sim/worlds/generated_plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace vantage::sim {
namespace {

// A row of rooms along the corridor, south (below it in y) or north of it.
struct Row {
  bool south = true;
  double depth_m = 0.0;
  std::vector<double> widths_m;
  std::vector<int> rooms;  // per slot, its room
  std::vector<int> rects;  // per slot, the rect facing the corridor
};

void Require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument("generated building settings: " + what);
}

void RequireRange(double lo, double hi, double floor, double ceiling, const std::string& what) {
  Require(std::isfinite(lo) && std::isfinite(hi) && lo >= floor && lo <= hi && hi <= ceiling,
          what + " must satisfy " + std::to_string(floor) + " <= min <= max <= " + std::to_string(ceiling));
}

void CheckSettings(const GeneratedBuildingSettings& s) {
  Require(s.min_rooms >= 1 && s.min_rooms <= s.max_rooms && s.max_rooms <= 40,
          "rooms must satisfy 1 <= min <= max <= 40");
  RequireRange(s.min_floor_area_m2, s.max_floor_area_m2, 10.0, 5000.0, "floor area");
  Require(s.max_floor_area_m2 >= 1.1 * s.min_floor_area_m2, "the floor area's range must be at least 10 % wide");
  RequireRange(s.min_room_width_m, s.max_room_width_m, 2.0, 50.0, "room width");
  RequireRange(s.min_room_depth_m, s.max_room_depth_m, 2.5, 50.0, "room depth");
  RequireRange(s.min_corridor_width_m, s.max_corridor_width_m, 1.2, 10.0, "corridor width");
  RequireRange(s.min_room_height_m, s.max_room_height_m, 2.4, 10.0, "room height");
  RequireRange(s.min_double_height_m, s.max_double_height_m, s.max_room_height_m, 20.0, "double height");
  Require(std::isfinite(s.wall_thickness_m) && s.wall_thickness_m >= 0.05 && s.wall_thickness_m <= 1.0,
          "wall thickness must be in [0.05, 1] m");
  Require(!s.door_widths_m.empty(), "door widths must not be empty");
  for (double width : s.door_widths_m)
    Require(std::isfinite(width) && width >= 0.5 && width <= 1.6, "door widths must be in [0.5, 1.6] m");
  for (double chance : {s.two_sided_chance, s.l_shaped_chance, s.double_height_chance, s.through_neighbour_chance,
                        s.neighbour_door_chance}) {
    Require(chance >= 0.0 && chance <= 1.0, "chances must be in [0, 1]");
  }
  Require(std::isfinite(s.column_spacing_m) && s.column_spacing_m >= 2.0, "column spacing must be at least 2 m");
  Require(std::isfinite(s.min_column_room_m) && s.min_column_room_m > 0.0, "column room size must be positive");
}

// Draws are made in a fixed order, so a plan depends on nothing but the settings and the seed.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) {
    // A stream of its own, apart from the builder's (seeded with the same number) that places the contents.
    std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), 0x706c616eu};
    rng_.seed(sequence);
  }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * std::uniform_real_distribution<double>(0, 1)(rng_); }
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool Chance(double p) { return Uniform(0, 1) < p; }

 private:
  std::mt19937_64 rng_;
};

double RowLength(const Row& row, double scale, double wall_m) {
  double length = 0.0;
  for (double width : row.widths_m) length += width * scale;
  return length + static_cast<double>(row.widths_m.size() - 1) * wall_m;
}

}  // namespace

double GeneratedPlan::FloorAreaM2() const {
  double area = 0.0;
  for (const PlanRect& rect : rects) area += rect.Area();
  return area;
}

int GeneratedPlan::RoomCount() const {
  return static_cast<int>(std::count_if(rooms.begin(), rooms.end(), [](const PlanRoom& r) { return !r.corridor; }));
}

double GeneratedPlan::MaxHeightM() const {
  double height = 0.0;
  for (const PlanRoom& room : rooms) height = std::max(height, room.height_m);
  return height;
}

GeneratedPlan PlanGeneratedBuilding(const GeneratedBuildingSettings& s, std::uint64_t seed) {
  CheckSettings(s);
  Draw draw(seed);
  const double t = s.wall_thickness_m;
  auto height = [&] { return std::round(draw.Uniform(s.min_room_height_m, s.max_room_height_m) * 20) / 20; };

  // Rooms per side, their widths along the corridor and each side's depth.
  const int room_count = draw.Int(s.min_rooms, s.max_rooms);
  const bool two_sided = room_count >= 4 && draw.Chance(s.two_sided_chance);
  const int south_count = two_sided ? (room_count + draw.Int(0, 1)) / 2 : room_count;
  std::vector<Row> rows(two_sided ? 2 : 1);
  rows[0].widths_m.resize(static_cast<std::size_t>(south_count));
  if (two_sided) {
    rows[1].south = false;
    rows[1].widths_m.resize(static_cast<std::size_t>(room_count - south_count));
  }
  for (Row& row : rows) {
    row.depth_m = draw.Uniform(s.min_room_depth_m, s.max_room_depth_m);
    for (double& width : row.widths_m) width = draw.Uniform(s.min_room_width_m, s.max_room_width_m);
  }
  const double corridor_width = draw.Uniform(s.min_corridor_width_m, s.max_corridor_width_m);

  // Scale the rooms (not the corridor's width) until the floor area is in range; the shorter side's rooms are
  // stretched to the longer side's length, so the building is a rectangle.
  double scale = 1.0, length = 0.0;
  for (int iteration = 0;; ++iteration) {
    length = 0.0;
    for (const Row& row : rows) length = std::max(length, RowLength(row, scale, t));
    double area = length * corridor_width;
    for (const Row& row : rows)
      area += (length - static_cast<double>(row.widths_m.size() - 1) * t) * row.depth_m * scale;
    // A margin inside the range: an L-shaped room, cut later, changes the area by up to a wall's width times a room's.
    if (area >= s.min_floor_area_m2 * 1.03 && area <= s.max_floor_area_m2 * 0.97) break;
    if (iteration == 20) throw std::invalid_argument("generated building settings: floor area out of reach");
    const double target = std::clamp(area, s.min_floor_area_m2 * 1.04, s.max_floor_area_m2 * 0.96);
    scale *= std::sqrt(target / area);
  }

  GeneratedPlan plan;
  plan.wall_thickness_m = t;
  auto add_room = [&](PlanRoom room) {
    plan.rooms.push_back(std::move(room));
    return static_cast<int>(plan.rooms.size()) - 1;
  };
  auto add_rect = [&](int room, const PlanRect& rect) {
    plan.rects.push_back(rect);
    plan.rect_room.push_back(room);
    plan.rooms[static_cast<std::size_t>(room)].rects.push_back(static_cast<int>(plan.rects.size()) - 1);
    return static_cast<int>(plan.rects.size()) - 1;
  };
  const double south_depth = rows[0].depth_m * scale;
  const double corridor_y0 = south_depth + t, corridor_y1 = corridor_y0 + corridor_width;
  const int corridor = add_room({.rects = {}, .height_m = height(), .corridor = true, .double_height = false});
  const int corridor_rect = add_rect(corridor, {0.0, corridor_y0, length, corridor_y1});
  plan.start = {1.2, (corridor_y0 + corridor_y1) / 2, 0.0};

  std::vector<std::vector<PlanRect>> slots(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    Row& row = rows[r];
    const double depth = row.depth_m * scale;
    const double y0 = row.south ? 0.0 : corridor_y1 + t;
    const double walls = static_cast<double>(row.widths_m.size() - 1) * t;
    const double stretch = (length - walls) / (RowLength(row, scale, t) - walls);
    double x = 0.0;
    for (std::size_t i = 0; i < row.widths_m.size(); ++i) {
      const double width = i + 1 == row.widths_m.size() ? length - x : row.widths_m[i] * scale * stretch;
      slots[r].push_back({x, y0, x + width, y0 + depth});
      x += width + t;
    }
  }

  // One L-shaped room: it takes the far part of its neighbour's slot, behind the neighbour.
  int l_row = -1, l_slot = -1, l_owner = -1;
  double far_share = 0.0;
  if (draw.Chance(s.l_shaped_chance)) {
    std::vector<std::pair<int, int>> pairs;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].depth_m * scale < 5.0) continue;
      for (std::size_t i = 0; i + 1 < slots[r].size(); ++i)
        pairs.emplace_back(static_cast<int>(r), static_cast<int>(i));
    }
    if (!pairs.empty()) {
      const auto [row, slot] = pairs[static_cast<std::size_t>(draw.Int(0, static_cast<int>(pairs.size()) - 1))];
      l_row = row;
      l_slot = slot;
      l_owner = slot + draw.Int(0, 1);
      far_share = draw.Uniform(0.35, 0.45);
    }
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    Row& row = rows[r];
    for (std::size_t i = 0; i < slots[r].size(); ++i) {
      PlanRect rect = slots[r][i];
      const int room = add_room({.rects = {}, .height_m = height(), .corridor = false, .double_height = false});
      const bool in_pair =
          static_cast<int>(r) == l_row && (static_cast<int>(i) == l_slot || static_cast<int>(i) == l_slot + 1);
      const double far_depth = far_share * (rect.max_y - rect.min_y);
      if (in_pair && static_cast<int>(i) != l_owner) {
        // The neighbour keeps the part near the corridor, a wall away from the owner's wing.
        if (row.south) {
          rect.min_y += far_depth + t;
        } else {
          rect.max_y -= far_depth + t;
        }
      }
      row.rooms.push_back(room);
      row.rects.push_back(add_rect(room, rect));
    }
    if (static_cast<int>(r) != l_row) continue;
    // The owner's wing: from its own side wall across the neighbour's slot, in the far part.
    const PlanRect& owner = slots[r][static_cast<std::size_t>(l_owner)];
    const PlanRect& other = slots[r][static_cast<std::size_t>(l_owner == l_slot ? l_slot + 1 : l_slot)];
    const double far_depth = far_share * (owner.max_y - owner.min_y);
    PlanRect wing = l_owner == l_slot ? PlanRect{owner.max_x, owner.min_y, other.max_x, owner.max_y}
                                      : PlanRect{other.min_x, owner.min_y, owner.min_x, owner.max_y};
    if (row.south) {
      wing.max_y = wing.min_y + far_depth;
    } else {
      wing.min_y = wing.max_y - far_depth;
    }
    add_rect(row.rooms[static_cast<std::size_t>(l_owner)], wing);
  }
  auto in_l_pair = [&](int r, int i) { return r == l_row && (i == l_slot || i == l_slot + 1); };

  // One double-height room: the largest, if it is large enough to be a hall.
  if (draw.Chance(s.double_height_chance)) {
    int largest = -1;
    double largest_area = 25.0;
    for (std::size_t room = 0; room < plan.rooms.size(); ++room) {
      if (plan.rooms[room].corridor) continue;
      double area = 0.0;
      for (int rect : plan.rooms[room].rects) area += plan.rects[static_cast<std::size_t>(rect)].Area();
      if (area > largest_area) {
        largest_area = area;
        largest = static_cast<int>(room);
      }
    }
    if (largest >= 0) {
      PlanRoom& hall = plan.rooms[static_cast<std::size_t>(largest)];
      hall.height_m = std::round(draw.Uniform(s.min_double_height_m, s.max_double_height_m) * 20) / 20;
      hall.double_height = true;
    }
  }

  // Doors: every room opens onto the corridor but one that may open only onto its neighbour; some neighbours are
  // joined; the corridor's ends are closed exits.
  auto door_width = [&] {
    return s.door_widths_m[static_cast<std::size_t>(draw.Int(0, static_cast<int>(s.door_widths_m.size()) - 1))];
  };
  // Open leaves stand into the room at the +x or +y end of their opening, as long as the door is wide (up to 1.2 m).
  // A door between neighbours sits in the room's +x wall; its leaf stays `kLeafClearance_m` from the corridor wall,
  // and the leaf of the room's corridor door as far from the +x wall, where the rooms are large enough, so the two
  // leaves never close off the corner between them (the base, turned any way, needs 0.7 m).
  constexpr double kLeafClearance_m = 2.0;
  enum class Keep { kNone, kHighEndClear, kLowEndClear };
  auto add_door = [&](int rect, Side side, double wall_length_m, bool open, int other_room, Keep keep) {
    const double width = door_width();
    const double lo = keep == Keep::kLowEndClear ? std::max(0.4, kLeafClearance_m - width) : 0.4;
    const double hi = wall_length_m - width - (keep == Keep::kHighEndClear ? kLeafClearance_m : 0.4);
    const double offset = draw.Uniform(lo, std::max(lo, hi));
    plan.doors.push_back({rect, side, offset, width, open, plan.rect_room[static_cast<std::size_t>(rect)], other_room});
  };
  int via_row = -1, via_slot = -1, via_neighbour = -1;
  if (draw.Chance(s.through_neighbour_chance)) {
    std::vector<std::array<int, 3>> choices;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const int n = static_cast<int>(slots[r].size());
      for (int i = 0; i < n; ++i) {
        for (int j : {i - 1, i + 1}) {
          if (j < 0 || j >= n || in_l_pair(static_cast<int>(r), i) || in_l_pair(static_cast<int>(r), j)) continue;
          choices.push_back({static_cast<int>(r), i, j});
        }
      }
    }
    if (!choices.empty()) {
      const auto& choice = choices[static_cast<std::size_t>(draw.Int(0, static_cast<int>(choices.size()) - 1))];
      via_row = choice[0];
      via_slot = choice[1];
      via_neighbour = choice[2];
    }
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    for (std::size_t i = 0; i < row.rects.size(); ++i) {
      if (static_cast<int>(r) == via_row && static_cast<int>(i) == via_slot) continue;
      const PlanRect& rect = plan.rects[static_cast<std::size_t>(row.rects[i])];
      const bool right_neighbour = i + 1 < row.rects.size() && !in_l_pair(static_cast<int>(r), static_cast<int>(i)) &&
                                   !in_l_pair(static_cast<int>(r), static_cast<int>(i) + 1);
      add_door(row.rects[i], row.south ? Side::kMaxY : Side::kMinY, rect.max_x - rect.min_x, /*open=*/true, corridor,
               right_neighbour ? Keep::kHighEndClear : Keep::kNone);
    }
    for (std::size_t i = 0; i + 1 < row.rects.size(); ++i) {
      if (in_l_pair(static_cast<int>(r), static_cast<int>(i)) ||
          in_l_pair(static_cast<int>(r), static_cast<int>(i) + 1))
        continue;
      const bool via = static_cast<int>(r) == via_row && std::min(via_slot, via_neighbour) == static_cast<int>(i);
      if (!via && !draw.Chance(s.neighbour_door_chance)) continue;
      const PlanRect& rect = plan.rects[static_cast<std::size_t>(row.rects[i])];
      add_door(row.rects[i], Side::kMaxX, rect.max_y - rect.min_y, /*open=*/via || draw.Chance(0.5), row.rooms[i + 1],
               row.south ? Keep::kHighEndClear : Keep::kLowEndClear);
    }
  }
  // The narrowest door width on at least one open door (the first room's), so every building has one.
  const double narrowest = *std::min_element(s.door_widths_m.begin(), s.door_widths_m.end());
  if (std::none_of(plan.doors.begin(), plan.doors.end(),
                   [&](const PlanDoor& d) { return d.open && d.width_m == narrowest; })) {
    plan.doors.front().width_m = narrowest;
  }
  const double exit_width = std::min(1.0, corridor_width - 0.4);
  for (Side side : {Side::kMinX, Side::kMaxX}) {
    plan.doors.push_back({corridor_rect, side, (corridor_width - exit_width) / 2, exit_width, false, corridor, -1});
  }
  return plan;
}

}  // namespace vantage::sim
