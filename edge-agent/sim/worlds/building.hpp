#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/worlds/box_model.hpp"
#include "sim/worlds/thermal_field.hpp"
#include "sim/worlds/world.hpp"

namespace vantage::sim {

// An axis-aligned rectangle of the floor plan, in metres.
struct PlanRect {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;

  double Area() const { return (max_x - min_x) * (max_y - min_y); }
  PlanRect Grown(double margin_m) const {
    return {min_x - margin_m, min_y - margin_m, max_x + margin_m, max_y + margin_m};
  }
  bool Overlaps(const PlanRect& other) const {
    return min_x < other.max_x && other.min_x < max_x && min_y < other.max_y && other.min_y < max_y;
  }
};

// A side of a room; the wall behind it is what doors, windows and radiators sit in or on.
enum class Side { kMinX, kMaxX, kMinY, kMaxY };
enum class Axis { kX, kY };

// Dimensions and temperatures shared by everything a building is made of (metres, kelvin).
struct BuildingSettings {
  double height_m = 3.0;
  double wall_thickness_m = 0.2;
  double slab_m = 0.3;
  double door_width_m = 1.0;
  double door_height_m = 2.1;
  double door_frame_m = 0.05;
  double door_leaf_m = 0.04;
  double window_sill_m = 0.9;
  double window_head_m = 2.2;
  double window_pane_m = 0.06;
  double clearance_height_m = 1.8;  // the robot with its mast and scanner: lower obstacles block the floor
  double floor_resolution_m = 0.02;
  // Temperatures: indoor air about 21 °C, the envelope a little colder, glass much colder, heating hot.
  double wall_k = 293.15;
  double floor_k = 292.15;
  double ceiling_k = 294.15;
  double structure_k = 293.15;  // columns, beams
  double furniture_k = 294.15;
  double door_k = 293.65;
  double window_k = 283.15;
  double radiator_k = 318.15;
  double duct_k = 289.15;  // cold supply air
  double envelope_joint_delta_k = -3.0;
  double envelope_joint_width_m = 0.25;
  double window_halo_delta_k = -2.0;
  double radiator_plume_delta_k = 4.0;
};

// Builds a world from rooms and what is in them. Rooms are carved out of solid mass, so walls have their thickness
// wherever two rooms are `wall_thickness_m` apart; the surface is then the exposed faces only (see box_model.hpp).
class BuildingBuilder {
 public:
  BuildingBuilder(std::string name, std::uint64_t seed, BuildingSettings settings);

  const BuildingSettings& settings() const { return settings_; }
  std::mt19937_64& rng() { return rng_; }
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  const PlanRect& room(int index) const { return rooms_.at(static_cast<std::size_t>(index)); }
  double room_height_m(int index) const { return room_heights_m_.at(static_cast<std::size_t>(index)); }

  int AddRoom(const PlanRect& rect) { return AddRoom(rect, settings_.height_m); }
  // A room of its own height: the building is as high as its highest room, and a lower room's ceiling is a slab of
  // ceiling class filling the storey above it. Beams hang from the room's own ceiling.
  int AddRoom(const PlanRect& rect, double height_m);
  // A door in a room's side, `offset_m` from the side's lower end, through the wall; an open door's leaf stands
  // swung into this room at the far end of the opening, a closed one blocks the opening. The outdoors is not part of
  // a world, so a door in the outer wall must be closed (Build throws otherwise); its leaf is flush with the outside.
  void AddDoor(int room, Side side, double offset_m, bool open) {
    AddDoor(room, side, offset_m, open, settings_.door_width_m);
  }
  void AddDoor(int room, Side side, double offset_m, bool open, double width_m);
  void AddWindow(int room, Side side, double offset_m, double width_m);
  void AddRadiator(int room, Side side, double offset_m, double width_m);
  void AddColumn(double centre_x_m, double centre_y_m, double side_m);
  // Structure and MEP spanning a room from wall to wall along `along`, centred at `position_m` across.
  void AddBeam(int room, Axis along, double position_m, double width_m, double depth_m);
  void AddDuct(int room, Axis along, double position_m, double width_m, double bottom_z_m, double top_z_m);
  // A pipe stops short of the walls (capped), so it never cuts into another surface.
  void AddPipe(int room, Axis along, double position_m, double centre_z_m, double radius_m, double temperature_k);
  void AddTable(const PlanRect& top, double height_m);
  void AddChair(double centre_x_m, double centre_y_m, Side back);
  void AddSolid(const Eigen::Vector3d& min, const Eigen::Vector3d& max, SurfaceClass surface_class,
                double temperature_k);

  // Keeps a floor area free of placed objects (a door's approach, the start, a passage).
  void KeepClear(const PlanRect& rect) { occupied_.push_back(rect); }
  // A random spot in a room for an object of the given size, `wall_gap_m` from the walls and `gap_m` from anything
  // placed or kept clear, so the base can always pass between objects. Throws when there is no room left.
  PlanRect Place(int room, double size_x_m, double size_y_m, double wall_gap_m, double gap_m);

  void SetStart(const drivers::Waypoint& start);
  World Build();

 private:
  struct Door {
    int room;
    Side side;
    double offset_m;
    bool open;
    double width_m;
  };
  void AddDoorSteps(const Door& door, bool exterior);
  struct Pipe {
    Eigen::Vector3d from, to;
    double radius_m, temperature_k;
  };
  // A box against a room's side: `along` from the side's lower end, `out` from the wall face outwards (negative is
  // inside the room), z from the floor.
  BoxStep SideBox(int room, Side side, double along0, double along1, double out0, double out1, double z0,
                  double z1) const;
  void Fill(BoxStep step);
  void Carve(BoxStep step);

  std::string name_;
  std::uint64_t seed_;
  BuildingSettings settings_;
  std::mt19937_64 rng_;
  std::vector<PlanRect> rooms_;
  std::vector<double> room_heights_m_;
  std::vector<BoxStep> carves_;  // rooms and openings, applied before the fills
  std::vector<BoxStep> fills_;
  std::vector<Door> doors_;
  std::vector<Pipe> pipes_;
  std::vector<PlanRect> occupied_;
  ThermalField thermal_;
  drivers::Waypoint start_;
};

}  // namespace vantage::sim
