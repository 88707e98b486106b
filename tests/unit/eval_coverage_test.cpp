#include <gtest/gtest.h>

#include "eval/coverage.hpp"
#include "eval/raster_coverage.hpp"
#include "sim/mesh_io/mesh.hpp"

namespace vantage::eval {
namespace {

// A 4 × 3 m wall in the plane x = 0 (y ∈ [0, 4], z ∈ [0, 3]), facing +x.
sim::TriangleMesh SingleWall() {
  sim::TriangleMesh mesh;
  sim::AddQuad(mesh, {0, 0, 0}, {0, 4, 0}, {0, 0, 3}, sim::SurfaceClass::kWall);
  return mesh;
}

// Points on a 1 cm grid over y ∈ [y0, y1], z ∈ [0, 3], `offset` off the wall.
std::vector<Eigen::Vector3d> GridPoints(double y0, double y1, double offset) {
  std::vector<Eigen::Vector3d> points;
  for (double y = y0; y <= y1 + 1e-9; y += 0.01) {
    for (double z = 0; z <= 3.0 + 1e-9; z += 0.01) points.emplace_back(offset, y, z);
  }
  return points;
}

TEST(Coverage, HalfAWallIsFiftyPercent) {
  const auto samples = sim::SampleSurface(SingleWall(), 0.02);
  const CoverageResult result = Coverage(samples, GridPoints(0.0, 2.0, 0.0), 0.02);
  EXPECT_NEAR(result.overall.share(), 0.5, 0.01);
  EXPECT_NEAR(result.overall.total_m2, 12.0, 1e-9);
  EXPECT_NEAR(result.by_group[static_cast<int>(sim::ClassGroup::kStructural)].share(), 0.5, 0.01);
  EXPECT_EQ(result.by_group[static_cast<int>(sim::ClassGroup::kMep)].total_m2, 0.0);
}

TEST(Coverage, PointsFartherThanTheDistanceCoverNothing) {
  const auto samples = sim::SampleSurface(SingleWall(), 0.02);
  EXPECT_NEAR(Coverage(samples, GridPoints(0.0, 4.0, 0.03), 0.02).overall.share(), 0.0, 1e-12);
  EXPECT_NEAR(Coverage(samples, GridPoints(0.0, 4.0, 0.015), 0.02).overall.share(), 1.0, 1e-12);
  EXPECT_EQ(Coverage(samples, {}, 0.02).overall.share(), 0.0);
}

TEST(Coverage, ClassesAreReportedSeparately) {
  sim::TriangleMesh mesh = SingleWall();
  sim::AddQuad(mesh, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, sim::SurfaceClass::kFurniture);  // 1 m² table top at z = 0
  const auto samples = sim::SampleSurface(mesh, 0.02);
  const CoverageResult result = Coverage(samples, GridPoints(0.0, 4.0, 0.0), 0.02);
  EXPECT_NEAR(result.by_class[static_cast<int>(sim::SurfaceClass::kWall)].share(), 1.0, 1e-12);
  EXPECT_NEAR(result.by_group[static_cast<int>(sim::ClassGroup::kFurniture)].share(), 0.0, 1e-12);
  EXPECT_NEAR(result.overall.share(), 12.0 / 13.0, 0.005);
}

TEST(Coverage, TallyWithinAMaskReportsThatPartAlone) {
  const auto samples = sim::SampleSurface(SingleWall(), 0.02);
  const auto covered = CoveredSamples(samples, GridPoints(0.0, 2.0, 0.0), 0.02);
  std::vector<std::uint8_t> left_quarter(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) left_quarter[i] = samples[i].point.y() < 1.0 ? 1 : 0;
  const CoverageResult within = TallyCoverage(samples, covered, left_quarter);
  EXPECT_NEAR(within.overall.total_m2, 3.0, 0.03);
  EXPECT_NEAR(within.overall.share(), 1.0, 1e-12);
  EXPECT_NEAR(TallyCoverage(samples, covered).overall.share(), 0.5, 0.01);
}

// A floor of nearly 2 × 1 m at z = 0 on a 0.1 m raster: 200 cells (its edges kept off the cell boundaries, so no
// sample lands on one).
TEST(RasterCoverage, CountsGroundTruthCellsHoldingAPoint) {
  sim::TriangleMesh mesh;
  sim::AddQuad(mesh, {0.005, 0.005, 0}, {1.99, 0, 0}, {0, 0.99, 0}, sim::SurfaceClass::kFloor);
  const auto samples = sim::SampleSurface(mesh, 0.02);
  std::vector<Eigen::Vector3d> points;
  for (int x = 0; x < 5; ++x) {  // one point in each cell with x < 0.5: 5 × 10 cells
    for (int y = 0; y < 10; ++y) points.emplace_back(0.05 + 0.1 * x, 0.05 + 0.1 * y, 0.0);
  }
  points.emplace_back(1.55, 0.55, 2.5);  // above the floor: top-down, it still fills its cell
  points.emplace_back(1.56, 0.56, 0.0);  // the same cell again
  points.emplace_back(5.0, 5.0, 0.0);    // outside the ground truth: counts for nothing
  const RasterCoverage raster = ComputeRasterCoverage(samples, points, 0.1);
  EXPECT_EQ(raster.truth_cells, 200u);
  EXPECT_EQ(raster.covered_cells, 51u);
  EXPECT_NEAR(raster.share(), 51.0 / 200.0, 1e-12);
  EXPECT_EQ(ComputeRasterCoverage(samples, points, 0.5).truth_cells, 8u);
  EXPECT_EQ(ComputeRasterCoverage(samples, {}, 0.1).share(), 0.0);
}

}  // namespace
}  // namespace vantage::eval
