#include "mission/lib/unreached_goals.hpp"

#include <cmath>

namespace vantage::mission {

std::vector<v1::Pose2D> UnreachedGoals(const std::vector<v1::Plan>& plans,
                                       const std::vector<RegisteredScan>& registered, double reached_within_m) {
  std::vector<v1::Pose2D> unreached;
  for (const v1::Plan& plan : plans) {
    if (plan.stop() || !plan.has_next_pose()) continue;
    // `registered` is in sequence order: the first scan after the plan is where the robot scanned next.
    for (const RegisteredScan& scan : registered) {
      if (scan.sequence <= plan.after_scan()) continue;
      const double dx = scan.estimated_pose.x() - plan.next_pose().x();
      const double dy = scan.estimated_pose.y() - plan.next_pose().y();
      if (std::hypot(dx, dy) > reached_within_m) unreached.push_back(plan.next_pose());
      break;
    }
  }
  return unreached;
}

}  // namespace vantage::mission
