#include "mission/lib/rescan_route.hpp"

#include <cmath>

#include "mission/lib/task_pose.hpp"
#include "vantage/geometry/pose.hpp"

namespace vantage::mission {
namespace {

double Distance(const v1::Pose2D& a, const v1::Pose2D& b) { return std::hypot(b.x() - a.x(), b.y() - a.y()); }

v1::Pose2D Facing(double x, double y, const v1::Pose2D& from) {
  v1::Pose2D pose;
  pose.set_x(x);
  pose.set_y(y);
  pose.set_yaw_rad(std::atan2(y - from.y(), x - from.x()));
  return pose;
}

// The point at arc length `s` along the path, and the index of the segment it lies on.
v1::Pose2D PointAt(const std::vector<v1::Pose2D>& path, double s, std::size_t& segment) {
  for (segment = 0; segment + 1 < path.size(); ++segment) {
    const double length = Distance(path[segment], path[segment + 1]);
    if (s <= length || segment + 2 == path.size()) {
      const double t = length > 0.0 ? std::min(1.0, s / length) : 0.0;
      const v1::Pose2D& a = path[segment];
      const v1::Pose2D& b = path[segment + 1];
      return Facing(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), b);
    }
    s -= length;
  }
  segment = 0;
  return path.front();
}

}  // namespace

std::vector<v1::Pose2D> RetreatAlongPath(const std::vector<v1::Pose2D>& path, std::uint32_t failures) {
  const double length_m = RouteLength(path);
  if (length_m <= 0.0 || failures == 0) return {};
  // The robot stands where the previous attempt went: the path's end after the first failure, then each retreat point.
  std::size_t from_segment = 0;
  std::size_t to_segment = 0;
  const v1::Pose2D from = PointAt(path, length_m * std::ldexp(1.0, 1 - static_cast<int>(failures)), from_segment);
  const v1::Pose2D to = PointAt(path, length_m * std::ldexp(1.0, -static_cast<int>(failures)), to_segment);
  std::vector<v1::Pose2D> route;
  v1::Pose2D previous = from;
  // Back over the path's vertices between the two points, so the route keeps to the planner's collision-free path.
  for (std::size_t vertex = from_segment; vertex > to_segment; --vertex) {
    route.push_back(Facing(path[vertex].x(), path[vertex].y(), previous));
    previous = route.back();
  }
  route.push_back(Facing(to.x(), to.y(), previous));
  return route;
}

v1::Pose2D Sidestep(const Eigen::Isometry3d& prior, std::uint32_t failures, double nudge_m) {
  const double yaw = YawOf(prior);
  const double side = (failures % 2 == 1 ? 1.0 : -1.0) * M_PI / 2.0;
  v1::Pose2D nudged;
  nudged.set_x(prior.translation().x() + nudge_m * std::cos(yaw + side));
  nudged.set_y(prior.translation().y() + nudge_m * std::sin(yaw + side));
  nudged.set_yaw_rad(yaw);
  return nudged;
}

double RouteLength(const std::vector<v1::Pose2D>& route) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) length_m += Distance(route[i - 1], route[i]);
  return length_m;
}

RescanPlan PlanRescan(const v1::Mission& mission, const LastRegistration& failed,
                      const std::vector<RegisteredScan>& registered, const std::optional<StoredPlan>& away,
                      std::uint32_t failures, double nudge_m) {
  RescanPlan rescan;
  v1::Plan& plan = rescan.plan;
  plan.set_after_scan(failed.header.sequence());
  plan.set_phase(mission.phase());
  plan.set_scanner_height_m(mission.settings().scanner_height_m());
  if (registered.empty()) return rescan;
  const std::vector<v1::Pose2D> retreat =
      away && away->kind == "nbv" ? RetreatAlongPath({away->plan.path().begin(), away->plan.path().end()}, failures)
                                  : std::vector<v1::Pose2D>{};
  rescan.retreats = !retreat.empty();
  if (rescan.retreats) {
    for (const v1::Pose2D& waypoint : retreat) *plan.add_path() = waypoint;
    *plan.mutable_next_pose() = retreat.back();
    plan.set_path_length_m(RouteLength(retreat));
    return rescan;
  }
  const v1::Pose2D nudged =
      Sidestep(PriorFromOdometry(registered.back(), failed.header.odometry_pose()), failures, nudge_m);
  *plan.mutable_next_pose() = nudged;
  *plan.add_path() = nudged;
  plan.set_path_length_m(nudge_m);
  return rescan;
}

}  // namespace vantage::mission
