#include "model_conversion.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "vantage/wire/pose_conversion.hpp"

namespace vantage::thermal_model {
namespace {}  // namespace

v1::PlaneLabel ToProto(PlaneLabel label) {
  switch (label) {
    case PlaneLabel::kWall:
      return v1::PLANE_LABEL_WALL;
    case PlaneLabel::kFloor:
      return v1::PLANE_LABEL_FLOOR;
    case PlaneLabel::kCeiling:
      return v1::PLANE_LABEL_CEILING;
    case PlaneLabel::kOther:
      break;
  }
  return v1::PLANE_LABEL_OTHER;
}

PlaneLabel FromProto(v1::PlaneLabel label) {
  switch (label) {
    case v1::PLANE_LABEL_WALL:
      return PlaneLabel::kWall;
    case v1::PLANE_LABEL_FLOOR:
      return PlaneLabel::kFloor;
    case v1::PLANE_LABEL_CEILING:
      return PlaneLabel::kCeiling;
    default:
      return PlaneLabel::kOther;
  }
}

v1::Plane ToProto(const Plane& plane) {
  v1::Plane out;
  out.set_id(plane.id);
  out.set_label(ToProto(plane.label));
  out.set_confidence(plane.confidence);
  *out.mutable_normal() = ToVector(plane.normal);
  out.set_offset_m(plane.offset_m);
  *out.mutable_centroid() = ToVector(plane.centroid);
  for (const Eigen::Vector3d& vertex : plane.vertices) *out.add_vertices() = ToVector(vertex);
  for (const std::vector<Eigen::Vector3d>& hole : plane.holes) {
    v1::Ring* ring = out.add_holes();
    for (const Eigen::Vector3d& vertex : hole) *ring->add_vertices() = ToVector(vertex);
  }
  out.mutable_triangles()->Add(plane.triangles.begin(), plane.triangles.end());
  out.set_area_m2(plane.area_m2);
  out.set_points(plane.points);
  out.set_rmse_m(plane.rmse_m);
  return out;
}

Plane FromProto(const v1::Plane& plane) {
  Plane out;
  out.id = plane.id();
  out.label = FromProto(plane.label());
  out.confidence = plane.confidence();
  out.normal = FromVector(plane.normal());
  out.offset_m = plane.offset_m();
  out.centroid = FromVector(plane.centroid());
  for (const v1::Vector3& vertex : plane.vertices()) out.vertices.push_back(FromVector(vertex));
  for (const v1::Ring& ring : plane.holes()) {
    std::vector<Eigen::Vector3d>& hole = out.holes.emplace_back();
    for (const v1::Vector3& vertex : ring.vertices()) hole.push_back(FromVector(vertex));
  }
  out.triangles.assign(plane.triangles().begin(), plane.triangles().end());
  out.area_m2 = plane.area_m2();
  out.points = plane.points();
  out.rmse_m = plane.rmse_m();
  return out;
}

Eigen::Isometry3d CheckedPose(const v1::Pose& pose, const std::string& what, double max_coordinate_m) {
  const double numbers[] = {pose.x(), pose.y(), pose.z(), pose.qw(), pose.qx(), pose.qy(), pose.qz()};
  for (const double number : numbers) {
    if (!std::isfinite(number)) throw std::invalid_argument(what + ": the pose is not finite");
  }
  for (const double coordinate : {pose.x(), pose.y(), pose.z()}) {
    if (std::abs(coordinate) > max_coordinate_m) {
      throw std::invalid_argument(fmt::format("{}: the pose's position {} m is more than {} m from the origin", what,
                                              coordinate, max_coordinate_m));
    }
  }
  const double norm =
      std::sqrt(pose.qw() * pose.qw() + pose.qx() * pose.qx() + pose.qy() * pose.qy() + pose.qz() * pose.qz());
  // Poses come from the registration service as unit quaternions; a far-off length is a caller's bug, not noise.
  if (std::abs(norm - 1.0) > 1e-3) {
    throw std::invalid_argument(fmt::format("{}: the pose's quaternion has length {}, not 1", what, norm));
  }
  return ToIsometry(pose);
}

v1::Vector3 ToVector(const Eigen::Vector3d& vector) {
  v1::Vector3 out;
  out.set_x(vector.x());
  out.set_y(vector.y());
  out.set_z(vector.z());
  return out;
}

Eigen::Vector3d FromVector(const v1::Vector3& vector) { return {vector.x(), vector.y(), vector.z()}; }

}  // namespace vantage::thermal_model
