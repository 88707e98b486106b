#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace vantage::thermal_model {

// The role a plane plays in the building (MoPATD's structural elements are walls, floor and ceiling).
enum class PlaneLabel : std::uint8_t { kWall, kFloor, kCeiling, kOther };

// "wall", "floor", "ceiling", "other": the words planes.json, the REST API and the OBJ groups use.
std::string_view LabelName(PlaneLabel label);

// A polygon in a plane's own 2D frame (see PlaneFrame): one outer ring and its holes (doors, windows), each ring
// without a repeated closing vertex, the outer ring counter-clockwise and the holes clockwise.
struct Polygon2 {
  std::vector<Eigen::Vector2d> outline;
  std::vector<std::vector<Eigen::Vector2d>> holes;
};

// An orthonormal frame on a plane: a point (u, v) of it is origin + u·axis_u + v·axis_v; normal = axis_u × axis_v.
struct PlaneFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d axis_v = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// One planar structure of the parametric expression map, in the mission frame. Points x on the plane satisfy
// normal · x = offset_m; the normal points to the side the scanners saw the surface from (a floor's is +Z, a
// ceiling's −Z, a wall's into the room). One plane is one connected polygon: coplanar surfaces joined by nothing
// (two walls across a full-height gap) are two planes; a wall above and beside a door is one plane with a hole or a
// notch.
struct Plane {
  std::uint32_t id = 0;
  PlaneLabel label = PlaneLabel::kOther;
  double confidence = 0.0;  // 0..1: how sure the label is
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // the polygon's area centroid
  std::vector<Eigen::Vector3d> vertices;               // the outer ring, counter-clockwise seen against the normal
  std::vector<std::vector<Eigen::Vector3d>> holes;
  // Triangles over vertices then each hole's vertices in order (a flat index list, three per triangle), for OBJ
  // and the dashboard.
  std::vector<std::uint32_t> triangles;
  double area_m2 = 0.0;      // the polygon's area less its holes
  std::uint64_t points = 0;  // points (after the voxel filter) the plane was fitted to
  double rmse_m = 0.0;       // their RMS distance from the plane
};

}  // namespace vantage::thermal_model
