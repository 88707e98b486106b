#include <gtest/gtest.h>

#include "mission/lib/unreached_goals.hpp"

namespace vantage::mission {
namespace {

RegisteredScan ScanAt(std::uint32_t sequence, double x, double y) {
  RegisteredScan scan;
  scan.sequence = sequence;
  scan.estimated_pose.set_x(x);
  scan.estimated_pose.set_y(y);
  return scan;
}

v1::Plan PlanAfter(std::uint32_t scan, double x, double y) {
  v1::Plan plan;
  plan.set_after_scan(scan);
  plan.mutable_next_pose()->set_x(x);
  plan.mutable_next_pose()->set_y(y);
  return plan;
}

TEST(MissionUnreachedGoals, AGoalIsUnreachedWhenTheNextRegisteredScanIsFarFromIt) {
  // Goal after scan 1 reached within drift; goal after scan 2 not (the base stopped 2 m short); scan 4 failed
  // registration, so the goal after scan 3 is judged by scan 5; the goal after scan 5 has no scan yet.
  const std::vector<v1::Plan> plans = {PlanAfter(1, 5.0, 0.0), PlanAfter(2, 5.0, 4.0), PlanAfter(3, 1.0, 1.0),
                                       PlanAfter(5, 9.0, 9.0)};
  const std::vector<RegisteredScan> registered = {ScanAt(1, 0.0, 0.0), ScanAt(2, 5.3, 0.2), ScanAt(3, 5.1, 2.0),
                                                  ScanAt(5, 1.2, 1.1)};
  const std::vector<v1::Pose2D> unreached = UnreachedGoals(plans, registered, 0.75);
  ASSERT_EQ(unreached.size(), 1u);
  EXPECT_DOUBLE_EQ(unreached[0].x(), 5.0);
  EXPECT_DOUBLE_EQ(unreached[0].y(), 4.0);
  v1::Plan stop = PlanAfter(5, 3.0, 3.0);
  stop.set_stop(true);
  EXPECT_EQ(UnreachedGoals({stop}, {ScanAt(6, 0.0, 0.0)}, 0.75).size(), 0u) << "a stop plan has no goal";
}

}  // namespace
}  // namespace vantage::mission
