#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "vantage/nbv/rooms.hpp"
#include "vantage/nbv/strategy.hpp"
#include "vantage/nbv/structural_surface.hpp"
#include "vantage/nbv/thermal_view.hpp"

namespace vantage::nbv {
namespace {

// MoPATD's next best thermal scan (NBTS, 58.4): a candidate is worth the structural area (walls, floor, ceiling of
// the map) its thermal shots would sense for the first time; the candidates are ranked by it and the first, all being
// reachable, wins (no distance decay: MoPATD takes the first of its sorted list with a free path). The robot finishes
// the room it is in (room_sensed_share of the room's structural area sensed, or a best view under room_min_gain_share
// of it), then goes on to the next room: one beyond a door of this one first, the nearest by path among them. The
// phase stops when every room it can reach is finished. Rooms and doors come from the planner's own map (rooms.hpp).
class NbtsStrategy final : public PlanningStrategy {
 public:
  explicit NbtsStrategy(const NbvSettings& settings)
      : settings_(settings), camera_(ThermalCameraSettingsOf(settings)) {}

  void Prepare(const VoxelGrid& voxels, const std::vector<ScanViewpoint>& viewpoints, NbvPlan&) override {
    surface_ = ClassifyStructuralSurface(voxels, settings_.wall_min_occupied_share, settings_.scanner_height_m);
    std::vector<Eigen::Vector3d> origins;
    for (const ScanViewpoint& viewpoint : viewpoints) origins.push_back(viewpoint.origin);
    sensed_ = SensedStructuralFaces(voxels, surface_, origins, camera_);
  }

  void Locate(const ScoringContext& context, NbvPlan& plan) override {
    const Grid2D& grid = context.grid;
    grid_ = &grid;
    rooms_ = SegmentRooms(grid, settings_.min_room_area_m2);
    const std::size_t count = static_cast<std::size_t>(rooms_.room_count());
    structural_faces_.assign(count, 0.0);
    sensed_faces_.assign(count, 0.0);
    // Each face belongs to the room its free side looks into.
    const VoxelGrid& voxels = context.voxels;
    for (std::size_t index = 0; index < voxels.states.size(); ++index) {
      if (surface_.faces[index] == 0) continue;
      const Eigen::Vector3i voxel = CoordOf(voxels, index);
      for (int side = 0; side < 6; ++side) {
        if (!surface_.Has(index, side)) continue;
        Eigen::Vector3i front = voxel;
        front[side / 2] += side % 2 == 0 ? 1 : -1;
        const int room = RoomAt(rooms_, grid, voxels.CentreOf(front).head<2>());
        if (room < 0) continue;
        structural_faces_[static_cast<std::size_t>(room)] += 1.0;
        if ((sensed_[index] >> side & 1u) != 0) sensed_faces_[static_cast<std::size_t>(room)] += 1.0;
      }
    }
    // Path length to each room: to its nearest reachable cell.
    std::vector<double> distance(count, std::numeric_limits<double>::infinity());
    for (std::size_t cell = 0; cell < grid.cell_count(); ++cell) {
      const int room = rooms_.label[cell];
      if (room < 0 || context.field.distance_m[cell] == DistanceField::kUnreachable) continue;
      distance[static_cast<std::size_t>(room)] =
          std::min(distance[static_cast<std::size_t>(room)], context.field.distance_m[cell]);
    }
    robot_room_ = RoomAt(rooms_, grid, context.robot_xy);
    if (robot_room_ < 0 && count > 0)
      robot_room_ = static_cast<int>(std::min_element(distance.begin(), distance.end()) - distance.begin());
    std::vector<std::uint8_t> beyond_door(count, 0);
    for (const Door& door : rooms_.doors) {
      if (door.room_a == robot_room_) beyond_door[static_cast<std::size_t>(door.room_b)] = 1;
      if (door.room_b == robot_room_) beyond_door[static_cast<std::size_t>(door.room_a)] = 1;
    }
    // The rooms still to finish by their sensed share, in the order they are taken.
    order_.clear();
    for (std::size_t room = 0; room < count; ++room)
      if (structural_faces_[room] > 0.0 && distance[room] < std::numeric_limits<double>::infinity() &&
          sensed_faces_[room] < settings_.room_sensed_share * structural_faces_[room])
        order_.push_back(static_cast<int>(room));
    const auto rank = [&](int room) {
      return std::make_tuple(room != robot_room_, beyond_door[static_cast<std::size_t>(room)] == 0,
                             distance[static_cast<std::size_t>(room)]);
    };
    std::sort(order_.begin(), order_.end(), [&](int a, int b) { return rank(a) < rank(b); });

    const double face_m2 = FaceArea();
    plan.doors = rooms_.doors;
    plan.robot_room = robot_room_;
    plan.room_structural_m2.resize(count);
    plan.room_sensed_m2.resize(count);
    for (std::size_t room = 0; room < count; ++room) {
      plan.room_structural_m2[room] = structural_faces_[room] * face_m2;
      plan.room_sensed_m2[room] = sensed_faces_[room] * face_m2;
    }
  }

  bool Admits(const Eigen::Vector2d& xy) const override {
    // Locate comes after the candidates' grid is known; before it, every cell may be one.
    if (grid_ == nullptr) return true;
    const int room = RoomAt(rooms_, *grid_, xy);
    return std::find(order_.begin(), order_.end(), room) != order_.end();
  }

  bool RefinesBestCandidates() const override { return false; }

  std::vector<ScoredCandidate> Score(const ScoringContext& context,
                                     const std::vector<std::size_t>& cells) const override {
    PlacedCandidates placed = PlaceCandidates(context, cells);
    for (ScoredCandidate& candidate : placed.candidates) candidate.score = -1.0;  // not in the room planned in
    // Room by room in order: the first whose best view still senses enough is the one planned in; the views of the
    // rooms after it need not be judged.
    for (int room : order_) {
      std::vector<std::size_t> in_room;
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] < rooms_.label.size() && rooms_.label[cells[i]] == room) in_room.push_back(i);
      if (in_room.empty()) continue;
      std::vector<Eigen::Vector3d> origins;
      for (std::size_t i : in_room) origins.push_back(placed.origins[i]);
      const std::vector<std::uint32_t> gains = NewlySensedFaces(context.voxels, surface_, sensed_, origins, camera_);
      const double face_m2 = FaceArea();
      double best = 0.0;
      for (std::size_t k = 0; k < in_room.size(); ++k) {
        ScoredCandidate& candidate = placed.candidates[in_room[k]];
        candidate.gain = gains[k];
        candidate.value = gains[k] * face_m2;
        candidate.distance_m = candidate.path_length_m;
        best = std::max(best, candidate.value);
      }
      if (best < MinGainM2(room)) continue;  // finished: its best view senses too little
      target_room_ = room;
      // Ranked by the area sensed; of equal ones, the nearer.
      for (std::size_t i : in_room)
        placed.candidates[i].score = placed.candidates[i].value - 1e-6 * placed.candidates[i].path_length_m;
      break;
    }
    return std::move(placed.candidates);
  }

  std::optional<std::string> StopReason(const std::vector<ScoredCandidate>& scored, NbvPlan& plan) const override {
    plan.target_room = target_room_;
    const double face_m2 = FaceArea();
    if (target_room_ >= 0) {
      plan.best_value = scored.empty() ? 0.0 : scored.front().value;
      plan.stop_threshold = MinGainM2(target_room_);
      return std::nullopt;
    }
    plan.best_value = 0.0;
    plan.stop_threshold = 0.0;
    const double total = std::accumulate(structural_faces_.begin(), structural_faces_.end(), 0.0) * face_m2;
    const double sensed = std::accumulate(sensed_faces_.begin(), sensed_faces_.end(), 0.0) * face_m2;
    return fmt::format(
        "every room the robot can reach is finished: {} rooms, {:.0f} of their {:.0f} m² of structural surface sensed "
        "by the thermal camera ({:.1f} %); a room is finished at room_sensed_share {:.3g} % of its structural area "
        "sensed or when its best view would sense less than room_min_gain_share {:.3g} % of it",
        rooms_.room_count(), sensed, total, total > 0.0 ? 100.0 * sensed / total : 0.0,
        100.0 * settings_.room_sensed_share, 100.0 * settings_.room_min_gain_share);
  }

 private:
  static Eigen::Vector3i CoordOf(const VoxelGrid& grid, std::size_t index) {
    const std::size_t sx = static_cast<std::size_t>(grid.size.x()), sy = static_cast<std::size_t>(grid.size.y());
    return {static_cast<int>(index % sx), static_cast<int>((index / sx) % sy), static_cast<int>(index / (sx * sy))};
  }
  double FaceArea() const { return settings_.resolution_m * settings_.resolution_m; }
  double MinGainM2(int room) const {
    return settings_.room_min_gain_share * structural_faces_[static_cast<std::size_t>(room)] * FaceArea();
  }

  const NbvSettings& settings_;
  const ThermalCameraSettings camera_;
  StructuralSurface surface_;
  std::vector<std::uint8_t> sensed_;
  RoomMap rooms_;
  const Grid2D* grid_ = nullptr;                         // the plan's, set by Locate
  std::vector<double> structural_faces_, sensed_faces_;  // per room, in faces
  int robot_room_ = -1;
  std::vector<int> order_;
  // Set by Score once a room is found (a later call, such as the refinement's with no cells, keeps it): the strategy
  // is one object per plan.
  mutable int target_room_ = -1;
};

}  // namespace

std::unique_ptr<PlanningStrategy> MakeNbtsStrategy(const NbvSettings& settings) {
  return std::make_unique<NbtsStrategy>(settings);
}

}  // namespace vantage::nbv
