#include "sim/worlds/building.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vantage::sim {
namespace {

using V = Eigen::Vector3d;

bool AlongX(Side side) { return side == Side::kMinY || side == Side::kMaxY; }

}  // namespace

BuildingBuilder::BuildingBuilder(std::string name, std::uint64_t seed, BuildingSettings settings)
    : name_(std::move(name)), seed_(seed), settings_(settings), rng_(seed) {}

int BuildingBuilder::AddRoom(const PlanRect& rect, double height_m) {
  if (!(height_m > 0.0 && std::isfinite(height_m))) throw std::logic_error(name_ + ": a room needs a positive height");
  rooms_.push_back(rect);
  room_heights_m_.push_back(height_m);
  Carve({V(rect.min_x, rect.min_y, 0), V(rect.max_x, rect.max_y, height_m), false});
  return static_cast<int>(rooms_.size()) - 1;
}

BoxStep BuildingBuilder::SideBox(int room, Side side, double along0, double along1, double out0, double out1, double z0,
                                 double z1) const {
  const PlanRect& r = rooms_.at(static_cast<std::size_t>(room));
  BoxStep box;
  box.min.z() = z0;
  box.max.z() = z1;
  const double face = side == Side::kMinX   ? r.min_x
                      : side == Side::kMaxX ? r.max_x
                      : side == Side::kMinY ? r.min_y
                                            : r.max_y;
  const bool towards_min = side == Side::kMinX || side == Side::kMinY;
  const double lo = towards_min ? face - out1 : face + out0;
  const double hi = towards_min ? face - out0 : face + out1;
  if (AlongX(side)) {
    box.min.x() = r.min_x + along0;
    box.max.x() = r.min_x + along1;
    box.min.y() = lo;
    box.max.y() = hi;
  } else {
    box.min.y() = r.min_y + along0;
    box.max.y() = r.min_y + along1;
    box.min.x() = lo;
    box.max.x() = hi;
  }
  return box;
}

void BuildingBuilder::Fill(BoxStep step) {
  step.solid = true;
  fills_.push_back(step);
}

void BuildingBuilder::Carve(BoxStep step) {
  step.solid = false;
  carves_.push_back(step);
}

void BuildingBuilder::AddDoor(int room, Side side, double offset_m, bool open, double width_m) {
  doors_.push_back({room, side, offset_m, open, width_m});
  // Keep both approaches clear of furniture, a metre deep.
  const double t = settings_.wall_thickness_m, w = width_m;
  const BoxStep approach = SideBox(room, side, offset_m - 0.3, offset_m + w + 0.3, -1.2, t + 1.2, 0, 1);
  KeepClear({approach.min.x(), approach.min.y(), approach.max.x(), approach.max.y()});
}

void BuildingBuilder::AddDoorSteps(const Door& door, bool exterior) {
  const BuildingSettings& s = settings_;
  const double t = s.wall_thickness_m, f = s.door_frame_m, w = door.width_m, h = s.door_height_m;
  const double o = door.offset_m;
  Carve(SideBox(door.room, door.side, o - f, o + w + f, 0, t, 0, h + f));
  // The frame lines the opening: its faces are the door's jambs and head, flush with both wall faces.
  for (const BoxStep& frame : {SideBox(door.room, door.side, o - f, o, 0, t, 0, h + f),
                               SideBox(door.room, door.side, o + w, o + w + f, 0, t, 0, h + f),
                               SideBox(door.room, door.side, o, o + w, 0, t, h, h + f)}) {
    BoxStep step = frame;
    step.surface_class = SurfaceClass::kDoor;
    step.temperature_k = s.door_k;
    Fill(step);
  }
  const double leaf_out = exterior ? t - s.door_leaf_m : (t - s.door_leaf_m) / 2;
  BoxStep leaf = door.open ? SideBox(door.room, door.side, o + w - s.door_leaf_m, o + w, -w, 0, 0, h)
                           : SideBox(door.room, door.side, o, o + w, leaf_out, leaf_out + s.door_leaf_m, 0, h);
  leaf.surface_class = SurfaceClass::kDoor;
  leaf.temperature_k = s.door_k;
  Fill(leaf);
}

void BuildingBuilder::AddWindow(int room, Side side, double offset_m, double width_m) {
  const BuildingSettings& s = settings_;
  const double t = s.wall_thickness_m;
  Carve(SideBox(room, side, offset_m, offset_m + width_m, 0, t - s.window_pane_m, s.window_sill_m, s.window_head_m));
  BoxStep pane =
      SideBox(room, side, offset_m, offset_m + width_m, t - s.window_pane_m, t, s.window_sill_m, s.window_head_m);
  pane.surface_class = SurfaceClass::kWindow;
  pane.temperature_k = s.window_k;
  Fill(pane);
  const BoxStep face = SideBox(room, side, offset_m, offset_m + width_m, 0, 0, s.window_sill_m, s.window_head_m);
  thermal_.spots.push_back({(face.min + face.max) / 2, s.window_halo_delta_k, width_m / 2});
}

void BuildingBuilder::AddRadiator(int room, Side side, double offset_m, double width_m) {
  BoxStep radiator = SideBox(room, side, offset_m, offset_m + width_m, -0.13, -0.04, 0.15, 0.75);
  radiator.surface_class = SurfaceClass::kFurniture;
  radiator.temperature_k = settings_.radiator_k;
  Fill(radiator);
  const BoxStep above = SideBox(room, side, offset_m, offset_m + width_m, 0, 0, 1.1, 1.1);
  thermal_.spots.push_back({(above.min + above.max) / 2, settings_.radiator_plume_delta_k, 0.5});
  KeepClear({radiator.min.x(), radiator.min.y(), radiator.max.x(), radiator.max.y()});
}

void BuildingBuilder::AddColumn(double centre_x_m, double centre_y_m, double side_m) {
  const double half = side_m / 2;
  AddSolid(V(centre_x_m - half, centre_y_m - half, 0), V(centre_x_m + half, centre_y_m + half, settings_.height_m),
           SurfaceClass::kColumn, settings_.structure_k);
  KeepClear({centre_x_m - half, centre_y_m - half, centre_x_m + half, centre_y_m + half});
}

void BuildingBuilder::AddBeam(int room, Axis along, double position_m, double width_m, double depth_m) {
  const PlanRect& r = rooms_.at(static_cast<std::size_t>(room));
  const double h = room_height_m(room);
  if (along == Axis::kX) {
    AddSolid(V(r.min_x, position_m - width_m / 2, h - depth_m), V(r.max_x, position_m + width_m / 2, h),
             SurfaceClass::kBeam, settings_.structure_k);
  } else {
    AddSolid(V(position_m - width_m / 2, r.min_y, h - depth_m), V(position_m + width_m / 2, r.max_y, h),
             SurfaceClass::kBeam, settings_.structure_k);
  }
}

void BuildingBuilder::AddDuct(int room, Axis along, double position_m, double width_m, double bottom_z_m,
                              double top_z_m) {
  const PlanRect& r = rooms_.at(static_cast<std::size_t>(room));
  if (along == Axis::kX) {
    AddSolid(V(r.min_x, position_m - width_m / 2, bottom_z_m), V(r.max_x, position_m + width_m / 2, top_z_m),
             SurfaceClass::kDuct, settings_.duct_k);
  } else {
    AddSolid(V(position_m - width_m / 2, r.min_y, bottom_z_m), V(position_m + width_m / 2, r.max_y, top_z_m),
             SurfaceClass::kDuct, settings_.duct_k);
  }
}

void BuildingBuilder::AddPipe(int room, Axis along, double position_m, double centre_z_m, double radius_m,
                              double temperature_k) {
  const PlanRect& r = rooms_.at(static_cast<std::size_t>(room));
  constexpr double kWallGap = 0.05;
  if (along == Axis::kX) {
    pipes_.push_back({V(r.min_x + kWallGap, position_m, centre_z_m), V(r.max_x - kWallGap, position_m, centre_z_m),
                      radius_m, temperature_k});
  } else {
    pipes_.push_back({V(position_m, r.min_y + kWallGap, centre_z_m), V(position_m, r.max_y - kWallGap, centre_z_m),
                      radius_m, temperature_k});
  }
}

void BuildingBuilder::AddTable(const PlanRect& top, double height_m) {
  constexpr double kTop = 0.04, kLeg = 0.05, kInset = 0.03;
  const double k = settings_.furniture_k;
  AddSolid(V(top.min_x, top.min_y, height_m - kTop), V(top.max_x, top.max_y, height_m), SurfaceClass::kFurniture, k);
  for (double x : {top.min_x + kInset, top.max_x - kInset - kLeg}) {
    for (double y : {top.min_y + kInset, top.max_y - kInset - kLeg}) {
      AddSolid(V(x, y, 0), V(x + kLeg, y + kLeg, height_m - kTop), SurfaceClass::kFurniture, k);
    }
  }
}

void BuildingBuilder::AddChair(double centre_x_m, double centre_y_m, Side back) {
  constexpr double kHalf = 0.21, kSeat = 0.45, kSeatThickness = 0.03, kLeg = 0.03, kBack = 0.03, kBackTop = 0.9;
  const double k = settings_.furniture_k;
  const double x0 = centre_x_m - kHalf, x1 = centre_x_m + kHalf, y0 = centre_y_m - kHalf, y1 = centre_y_m + kHalf;
  AddSolid(V(x0, y0, kSeat - kSeatThickness), V(x1, y1, kSeat), SurfaceClass::kFurniture, k);
  for (double x : {x0, x1 - kLeg}) {
    for (double y : {y0, y1 - kLeg})
      AddSolid(V(x, y, 0), V(x + kLeg, y + kLeg, kSeat - kSeatThickness), SurfaceClass::kFurniture, k);
  }
  V back_min(x0, y0, kSeat), back_max(x1, y1, kBackTop);
  if (back == Side::kMinX) back_max.x() = x0 + kBack;
  if (back == Side::kMaxX) back_min.x() = x1 - kBack;
  if (back == Side::kMinY) back_max.y() = y0 + kBack;
  if (back == Side::kMaxY) back_min.y() = y1 - kBack;
  AddSolid(back_min, back_max, SurfaceClass::kFurniture, k);
}

void BuildingBuilder::AddSolid(const Eigen::Vector3d& min, const Eigen::Vector3d& max, SurfaceClass surface_class,
                               double temperature_k) {
  Fill({min, max, true, surface_class, temperature_k});
}

PlanRect BuildingBuilder::Place(int room, double size_x_m, double size_y_m, double wall_gap_m, double gap_m) {
  const PlanRect& r = rooms_.at(static_cast<std::size_t>(room));
  const double x_lo = r.min_x + wall_gap_m, x_hi = r.max_x - wall_gap_m - size_x_m;
  const double y_lo = r.min_y + wall_gap_m, y_hi = r.max_y - wall_gap_m - size_y_m;
  if (x_hi > x_lo && y_hi > y_lo) {
    for (int attempt = 0; attempt < 2000; ++attempt) {
      const double x = Uniform(x_lo, x_hi), y = Uniform(y_lo, y_hi);
      const PlanRect candidate{x, y, x + size_x_m, y + size_y_m};
      const PlanRect grown = candidate.Grown(gap_m);
      if (std::none_of(occupied_.begin(), occupied_.end(), [&](const PlanRect& o) { return grown.Overlaps(o); })) {
        occupied_.push_back(candidate);
        return candidate;
      }
    }
  }
  throw std::logic_error(name_ + ": no room left to place a " + std::to_string(size_x_m) + " x " +
                         std::to_string(size_y_m) + " m object in room " + std::to_string(room));
}

void BuildingBuilder::SetStart(const drivers::Waypoint& start) {
  start_ = start;
  KeepClear({start.x - 0.6, start.y - 0.6, start.x + 0.6, start.y + 0.6});
}

World BuildingBuilder::Build() {
  const BuildingSettings& s = settings_;
  if (rooms_.empty()) throw std::logic_error(name_ + ": a building needs a room");
  PlanRect outline = rooms_.front();
  for (const PlanRect& r : rooms_) {
    outline = {std::min(outline.min_x, r.min_x), std::min(outline.min_y, r.min_y), std::max(outline.max_x, r.max_x),
               std::max(outline.max_y, r.max_y)};
  }
  const PlanRect mass = outline.Grown(s.wall_thickness_m);
  auto on_outline = [&](double value, double bound) { return std::abs(value - bound) < 1e-9; };
  auto exterior_side = [&](const PlanRect& r, Side side) {
    switch (side) {
      case Side::kMinX:
        return on_outline(r.min_x, outline.min_x);
      case Side::kMaxX:
        return on_outline(r.max_x, outline.max_x);
      case Side::kMinY:
        return on_outline(r.min_y, outline.min_y);
      case Side::kMaxY:
        return on_outline(r.max_y, outline.max_y);
    }
    return false;
  };
  // Doors go in after the rooms and before what stands in them.
  const std::vector<BoxStep> room_carves = carves_;
  const std::vector<BoxStep> object_fills = fills_;
  carves_.clear();
  fills_.clear();
  for (const Door& door : doors_) {
    const bool exterior = exterior_side(rooms_.at(static_cast<std::size_t>(door.room)), door.side);
    if (exterior && door.open) throw std::logic_error(name_ + ": a door in the outer wall must be closed");
    AddDoorSteps(door, exterior);
  }
  const double h = *std::max_element(room_heights_m_.begin(), room_heights_m_.end());
  std::vector<BoxStep> steps = {
      {V(mass.min_x, mass.min_y, -s.slab_m), V(mass.max_x, mass.max_y, 0), true, SurfaceClass::kFloor, s.floor_k},
      {V(mass.min_x, mass.min_y, 0), V(mass.max_x, mass.max_y, h), true, SurfaceClass::kWall, s.wall_k},
      {V(mass.min_x, mass.min_y, h), V(mass.max_x, mass.max_y, h + s.slab_m), true, SurfaceClass::kCeiling,
       s.ceiling_k}};
  steps.insert(steps.end(), room_carves.begin(), room_carves.end());
  for (std::size_t i = 0; i < rooms_.size(); ++i) {
    const PlanRect& r = rooms_[i];
    if (room_heights_m_[i] >= h) continue;
    steps.push_back(
        {V(r.min_x, r.min_y, room_heights_m_[i]), V(r.max_x, r.max_y, h), true, SurfaceClass::kCeiling, s.ceiling_k});
  }
  steps.insert(steps.end(), carves_.begin(), carves_.end());
  steps.insert(steps.end(), fills_.begin(), fills_.end());
  steps.insert(steps.end(), object_fills.begin(), object_fills.end());

  World world;
  world.name = name_;
  world.seed = seed_;
  BoxModelSurface surface = MeshBoxModel(steps);
  world.mesh = std::move(surface.mesh);
  thermal_.base_k.clear();
  for (std::uint32_t step : surface.triangle_step)
    thermal_.base_k.push_back(static_cast<float>(steps[step].temperature_k));
  for (const Pipe& pipe : pipes_) {
    AddCylinder(world.mesh, pipe.from, pipe.to, pipe.radius_m, 16, SurfaceClass::kPipe);
    thermal_.base_k.resize(world.mesh.triangle_count(), static_cast<float>(pipe.temperature_k));
  }
  // Thermal bridges where the envelope's walls meet the slabs, and down the envelope's corners.
  for (std::size_t room = 0; room < rooms_.size(); ++room) {
    const PlanRect& r = rooms_[room];
    const double room_h = room_heights_m_[room];
    const V corners[4] = {V(r.min_x, r.min_y, 0), V(r.max_x, r.min_y, 0), V(r.max_x, r.max_y, 0),
                          V(r.min_x, r.max_y, 0)};
    const bool exterior[4] = {on_outline(r.min_y, outline.min_y), on_outline(r.max_x, outline.max_x),
                              on_outline(r.max_y, outline.max_y), on_outline(r.min_x, outline.min_x)};
    for (int i = 0; i < 4; ++i) {
      const V& a = corners[i];
      const V& b = corners[(i + 1) % 4];
      if (exterior[i]) {
        for (double z : {0.0, room_h}) {
          thermal_.lines.push_back(
              {a + V(0, 0, z), b + V(0, 0, z), s.envelope_joint_delta_k, s.envelope_joint_width_m});
        }
      }
      if (exterior[i] && exterior[(i + 3) % 4]) {
        thermal_.lines.push_back({a, a + V(0, 0, room_h), s.envelope_joint_delta_k, s.envelope_joint_width_m});
      }
    }
  }
  world.thermal = std::move(thermal_);
  world.floor = FloorOfBoxModel(steps, s.floor_resolution_m, s.clearance_height_m);
  world.default_start = start_;
  if (!FootprintFree(world, start_.x, start_.y, start_.yaw_rad)) {
    throw std::logic_error(name_ + ": the default start is not free floor");
  }
  return world;
}

}  // namespace vantage::sim
