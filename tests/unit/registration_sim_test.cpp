// Registration of a simulated mission (ray-cast TLS scans of the sim `lab` world) against ground truth: every scan
// starts from an odometry prior 40 cm / 5° off and must land within 5 mm / 0.05° of its true pose; the pose graph over
// all overlapping pairs must not make any scan worse, and must pull scans committed at wrong poses back.

#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "support/registration_sim_sequence.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/registration/combined_map.hpp"
#include "vantage/registration/refine_poses.hpp"
#include "vantage/registration/register_scan.hpp"

namespace vantage::registration {
namespace {

struct Sequential {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<RegistrationQuality> quality;
  CombinedMap map;
};

class SimMission : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    testing::SimSequenceSettings settings;
    settings.world = "lab";
    settings.scans = 8;
    // 0.5° steps (≈ 200 k points a scan) keep the suite to seconds; the benchmark runs the scanner's presets.
    settings.scan.horizontal_step_deg = 0.5;
    settings.scan.vertical_step_deg = 0.5;
    const sim::World world = sim::MakeWorld(settings.world, settings.world_seed);
    const sim::RayCaster caster(world.mesh);
    scans_ = new std::vector<testing::SimScan>(testing::MakeSimSequence(world, caster, settings));
    // Sequential registration, each scan against the map of all earlier ones. The mission frame is the world frame:
    // the first scan is committed at its true pose (normalization has its own tests), so poses compare directly.
    sequential_ = new Sequential;
    const RegistrationSettings registration;
    const std::vector<testing::SimScan>& scans = *scans_;
    sequential_->map.Put("0", Preprocess(scans[0].points, registration.preprocess), scans[0].truth);
    sequential_->poses.push_back(scans[0].truth);
    sequential_->quality.emplace_back();
    for (std::size_t i = 1; i < scans.size(); ++i) {
      const RegistrationResult result =
          RegisterScan({scans[i].points, false, scans[i].prior, scans[i].truth.translation().z()}, sequential_->map, {},
                       registration);
      std::printf(
          "scan %zu at (%.1f, %.1f): prior %.0f mm %.1f deg -> %.3f mm %.4f deg, %d it, %.2f s, fitness %.3f %s\n", i,
          scans[i].truth.translation().x(), scans[i].truth.translation().y(),
          TranslationDistance(scans[i].prior, scans[i].truth) * 1000, RotationAngleDeg(scans[i].prior, scans[i].truth),
          TranslationDistance(result.pose, scans[i].truth) * 1000, RotationAngleDeg(result.pose, scans[i].truth),
          result.quality.iterations, result.quality.time_s, result.quality.fitness, result.quality.reason.c_str());
      sequential_->map.Put(std::to_string(i), result.preprocessed, result.pose);
      sequential_->poses.push_back(result.pose);
      sequential_->quality.push_back(result.quality);
    }
  }
  static void TearDownTestSuite() {
    delete scans_;
    delete sequential_;
  }
  static std::vector<testing::SimScan>* scans_;
  static Sequential* sequential_;
};
std::vector<testing::SimScan>* SimMission::scans_ = nullptr;
Sequential* SimMission::sequential_ = nullptr;

double LargestError(const std::vector<Eigen::Isometry3d>& poses, const std::vector<testing::SimScan>& scans,
                    double& largest_deg) {
  double largest_m = 0.0;
  largest_deg = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    largest_m = std::max(largest_m, TranslationDistance(poses[i], scans[i].truth));
    largest_deg = std::max(largest_deg, RotationAngleDeg(poses[i], scans[i].truth));
  }
  return largest_m;
}

TEST_F(SimMission, EveryScanRegistersFromFortyCentimetresAndFiveDegrees) {
  const std::vector<testing::SimScan>& scans = *scans_;
  ASSERT_GE(scans.size(), 8u);
  for (std::size_t i = 1; i < scans.size(); ++i) {
    EXPECT_LE(TranslationDistance(sequential_->poses[i], scans[i].truth), 0.005) << "scan " << i;
    EXPECT_LE(RotationAngleDeg(sequential_->poses[i], scans[i].truth), 0.05) << "scan " << i;
    EXPECT_TRUE(sequential_->quality[i].passed) << "scan " << i << ": " << sequential_->quality[i].reason;
  }
}

TEST_F(SimMission, PoseGraphOverAllOverlappingPairsIsNoWorseThanSequential) {
  PairEdgeCache cache;
  const RefinedPoses refined = RefinePoses(sequential_->map, cache);
  double sequential_deg = 0.0, refined_deg = 0.0;
  const double sequential_m = LargestError(sequential_->poses, *scans_, sequential_deg);
  const double refined_m = LargestError(refined.poses, *scans_, refined_deg);
  std::printf(
      "pose graph: %zu edges (of %zu pairs), %d iterations; largest error sequential %.3f mm %.4f deg, "
      "refined %.3f mm %.4f deg\n",
      refined.edges, cache.size(), refined.iterations, sequential_m * 1000, sequential_deg, refined_m * 1000,
      refined_deg);
  // More edges than a chain: pairs beyond consecutive scans overlap too.
  EXPECT_GT(refined.edges, scans_->size());
  EXPECT_LE(refined_m, sequential_m + 1e-4);
  EXPECT_LE(refined_m, 0.005);
  EXPECT_LE(refined_deg, 0.05);
  // A second call registers no pair again.
  const RefinedPoses again = RefinePoses(sequential_->map, cache);
  EXPECT_EQ(again.new_edges, 0u);
}

// Scans committed 2 cm / 0.2° off (what a weak registration leaves) are pulled back by the pairs they overlap.
TEST_F(SimMission, PoseGraphPullsBackScansCommittedAtWrongPoses) {
  CombinedMap map = sequential_->map;
  std::mt19937_64 random(5);
  std::vector<Eigen::Isometry3d> committed = sequential_->poses;
  for (std::size_t i = 1; i < committed.size(); i += 2) {
    committed[i] = testing::WithOdometryError(committed[i], 0.02, 0.2, random);
    map.SetPose(std::to_string(i), committed[i]);
  }
  PairEdgeCache cache;
  const RefinedPoses refined = RefinePoses(map, cache);
  double committed_deg = 0.0, refined_deg = 0.0;
  const double committed_m = LargestError(committed, *scans_, committed_deg);
  const double refined_m = LargestError(refined.poses, *scans_, refined_deg);
  std::printf(
      "pose graph from wrong poses: %zu edges; largest error committed %.2f mm %.3f deg, refined %.3f mm "
      "%.4f deg\n",
      refined.edges, committed_m * 1000, committed_deg, refined_m * 1000, refined_deg);
  EXPECT_LE(refined_m, 0.005);
  EXPECT_LE(refined_deg, 0.05);
}

}  // namespace
}  // namespace vantage::registration
