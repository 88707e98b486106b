#include "vantage/thermal_model/doors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vantage/geometry/settings_check.hpp"
#include "vantage/thermal_model/plane_projection.hpp"
#include "vantage/thermal_model/polygon_measures.hpp"

namespace vantage::thermal_model {

namespace {

// The wall's polygon rasterised in its upright frame: solid where a cell's centre is inside it.
struct WallRaster {
  PlaneFrame frame;
  Polygon2 polygon;
  Eigen::Vector2d low = Eigen::Vector2d::Zero();
  double cell_m = 0.02;
  int columns = 0;
  int rows = 0;
  std::vector<std::uint8_t> solid;

  std::size_t Index(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(column);
  }
};

WallRaster RasteriseWall(const Plane& wall, double cell_m) {
  WallRaster raster;
  raster.cell_m = cell_m;
  raster.frame = FrameOnPlane(wall.normal, wall.offset_m, wall.centroid);
  raster.polygon.outline = ProjectOntoPlane(wall.vertices, raster.frame);
  for (const auto& hole : wall.holes) raster.polygon.holes.push_back(ProjectOntoPlane(hole, raster.frame));
  if (raster.polygon.outline.size() < 3) return raster;
  raster.low = raster.polygon.outline.front();
  Eigen::Vector2d high = raster.low;
  for (const Eigen::Vector2d& vertex : raster.polygon.outline) {
    raster.low = raster.low.cwiseMin(vertex);
    high = high.cwiseMax(vertex);
  }
  raster.columns = std::max(1, static_cast<int>(std::ceil((high.x() - raster.low.x()) / cell_m)));
  raster.rows = std::max(1, static_cast<int>(std::ceil((high.y() - raster.low.y()) / cell_m)));
  raster.solid.assign(static_cast<std::size_t>(raster.columns) * static_cast<std::size_t>(raster.rows), 0);
  for (int row = 0; row < raster.rows; ++row) {
    for (int column = 0; column < raster.columns; ++column) {
      const Eigen::Vector2d centre = raster.low + cell_m * Eigen::Vector2d(column + 0.5, row + 0.5);
      raster.solid[raster.Index(column, row)] = Contains(raster.polygon, centre) ? 1 : 0;
    }
  }
  return raster;
}

// The extent of one opening in raster cells.
struct Opening {
  int min_column = std::numeric_limits<int>::max();
  int max_column = -1;
  int min_row = std::numeric_limits<int>::max();
  int max_row = -1;
};

// 4-connected parts of the wall's bounding box outside its polygon: its holes, and its notches where they do not
// reach the box's left, right or top side (those are the wall's ragged ends and top, not openings in it).
std::vector<Opening> Openings(const WallRaster& raster) {
  std::vector<Opening> openings;
  std::vector<std::uint8_t> seen(raster.solid.size(), 0);
  std::vector<std::pair<int, int>> stack;
  for (int row = 0; row < raster.rows; ++row) {
    for (int column = 0; column < raster.columns; ++column) {
      if (raster.solid[raster.Index(column, row)] != 0 || seen[raster.Index(column, row)] != 0) continue;
      Opening opening;
      stack.assign(1, {column, row});
      seen[raster.Index(column, row)] = 1;
      while (!stack.empty()) {
        const auto [c, r] = stack.back();
        stack.pop_back();
        opening.min_column = std::min(opening.min_column, c);
        opening.max_column = std::max(opening.max_column, c);
        opening.min_row = std::min(opening.min_row, r);
        opening.max_row = std::max(opening.max_row, r);
        for (const auto& [nc, nr] :
             {std::pair{c - 1, r}, std::pair{c + 1, r}, std::pair{c, r - 1}, std::pair{c, r + 1}}) {
          if (nc < 0 || nr < 0 || nc >= raster.columns || nr >= raster.rows) continue;
          const std::size_t next = raster.Index(nc, nr);
          if (raster.solid[next] != 0 || seen[next] != 0) continue;
          seen[next] = 1;
          stack.push_back({nc, nr});
        }
      }
      const bool ragged =
          opening.min_column == 0 || opening.max_column == raster.columns - 1 || opening.max_row == raster.rows - 1;
      if (!ragged) openings.push_back(opening);
    }
  }
  return openings;
}

// The polygon's vertex coordinate (axis 0: u, 1: v) nearest `estimate` within one cell, else the estimate: the
// raster finds an opening to a cell, its polygon's corners give its edges exactly.
double SnapToVertex(const Polygon2& polygon, int axis, double estimate, double cell_m) {
  double best = estimate;
  double best_distance = cell_m;
  const auto consider = [&](const std::vector<Eigen::Vector2d>& ring) {
    for (const Eigen::Vector2d& vertex : ring) {
      const double distance = std::abs(vertex[axis] - estimate);
      if (distance < best_distance) {
        best_distance = distance;
        best = vertex[axis];
      }
    }
  };
  consider(polygon.outline);
  for (const auto& hole : polygon.holes) consider(hole);
  return best;
}

}  // namespace

std::optional<std::string> DoorSettings::Validate() const {
  SettingsCheck check;
  check.Above("robot_width_m", robot_width_m, 0.0, 5.0, "m")
      .Range("clearance_m", clearance_m, 0.0, 1.0, "m")
      .Above("min_height_m", min_height_m, 0.0, 5.0, "m")
      .Above("max_width_m", max_width_m, 0.0, 20.0, "m")
      .Require(max_width_m >= MinWidthM(), "max_width_m must be at least robot_width_m + 2 clearance_m")
      .Range("floor_tolerance_m", floor_tolerance_m, 0.0, 1.0, "m")
      .Range("raster_m", raster_m, 0.005, 0.2, "m")
      .Range("room_cell_m", room_cell_m, 0.02, 1.0, "m")
      .Above("side_distance_m", side_distance_m, 0.0, 5.0, "m")
      .Range("min_room_area_m2", min_room_area_m2, 0.0, 1000.0, "m²")
      .Range("wall_foot_height_m", wall_foot_height_m, 0.0, 5.0, "m");
  return check.error();
}

std::vector<Door> FindWallDoors(const Plane& wall, const DoorSettings& settings) {
  if (wall.label != PlaneLabel::kWall) return {};
  const WallRaster raster = RasteriseWall(wall, settings.raster_m);
  const double cell = raster.cell_m;
  const double foot_v = raster.low.y();
  std::vector<Door> doors;
  for (const Opening& opening : Openings(raster)) {
    const double bottom_v = SnapToVertex(raster.polygon, 1, raster.low.y() + cell * opening.min_row, cell);
    if (bottom_v - foot_v > settings.floor_tolerance_m) continue;  // a window
    const double left_u = SnapToVertex(raster.polygon, 0, raster.low.x() + cell * opening.min_column, cell);
    const double right_u = SnapToVertex(raster.polygon, 0, raster.low.x() + cell * (opening.max_column + 1), cell);
    const double top_v = SnapToVertex(raster.polygon, 1, raster.low.y() + cell * (opening.max_row + 1), cell);
    Door door;
    door.wall_plane_id = wall.id;
    door.width_m = right_u - left_u;
    door.height_m = top_v - foot_v;
    if (door.width_m < settings.MinWidthM() || door.width_m > settings.max_width_m ||
        door.height_m < settings.min_height_m) {
      continue;
    }
    const double middle_u = 0.5 * (left_u + right_u);
    door.centre_mission = LiftFromPlane({middle_u, foot_v + 0.5 * door.height_m}, raster.frame);
    const Eigen::Vector3d foot = LiftFromPlane({middle_u, foot_v}, raster.frame);
    door.front_mission = foot + settings.side_distance_m * raster.frame.normal;
    door.back_mission = foot - settings.side_distance_m * raster.frame.normal;
    doors.push_back(door);
  }
  return doors;
}

}  // namespace vantage::thermal_model
