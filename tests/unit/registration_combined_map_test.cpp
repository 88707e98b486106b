// The combined map's crop around the robot.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "registration_test_world.hpp"
#include "vantage/registration/combined_map.hpp"

namespace vantage::registration {
namespace {

TEST_F(RoomRegistration, CropIsBoundedAndFollowsTheNamedScans) {
  CombinedMap map;
  map.Put("a", Preprocess(*scan_a_small_), pose_a_);
  const std::size_t one = map.Crop(pose_a_.translation(), 20.0).points.size();
  map.Put("a-again", Preprocess(*scan_a_small_), pose_a_);  // the same surfaces twice: the crop must not double
  const std::size_t twice = map.Crop(pose_a_.translation(), 20.0).points.size();
  EXPECT_LE(twice, one + one / 50);
  EXPECT_LT(map.Crop(pose_a_.translation(), 2.0).points.size(), one / 2);
  EXPECT_TRUE(map.Crop(pose_a_.translation(), 20.0, {"missing"}).points.empty());
  map.Remove("a-again");
  EXPECT_EQ(map.ScanIds(), std::vector<std::string>{"a"});
}

}  // namespace
}  // namespace vantage::registration
