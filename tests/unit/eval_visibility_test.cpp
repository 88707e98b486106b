#include <gtest/gtest.h>

#include "eval/coverage.hpp"
#include "eval/sampled_surface.hpp"
#include "eval/viewpoints.hpp"
#include "eval/visibility.hpp"
#include "sim/mesh_io/mesh.hpp"
#include "sim/mesh_io/surface_sampling.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"

namespace vantage::eval {
namespace {

using V = Eigen::Vector3d;

// Floor, ceiling and four walls of the box [x0, x1] × [y0, y1] × [0, height], all facing inwards.
void AddRoom(sim::TriangleMesh& mesh, double x0, double y0, double x1, double y1, double height) {
  const double dx = x1 - x0, dy = y1 - y0;
  sim::AddQuad(mesh, V(x0, y0, 0), V(dx, 0, 0), V(0, dy, 0), sim::SurfaceClass::kFloor);
  sim::AddQuad(mesh, V(x0, y0, height), V(0, dy, 0), V(dx, 0, 0), sim::SurfaceClass::kCeiling);
  sim::AddQuad(mesh, V(x0, y0, 0), V(0, dy, 0), V(0, 0, height), sim::SurfaceClass::kWall);  // x = x0, faces +x
  sim::AddQuad(mesh, V(x1, y0, 0), V(0, 0, height), V(0, dy, 0), sim::SurfaceClass::kWall);  // x = x1, faces -x
  sim::AddQuad(mesh, V(x0, y0, 0), V(0, 0, height), V(dx, 0, 0), sim::SurfaceClass::kWall);  // y = y0, faces +y
  sim::AddQuad(mesh, V(x0, y1, 0), V(dx, 0, 0), V(0, 0, height), sim::SurfaceClass::kWall);  // y = y1, faces -y
}

sim::World EmptyWorld(double max_x, double max_y) {
  sim::World world;
  world.name = "test";
  world.floor = sim::FloorGrid::Blocked(-0.5, -0.5, max_x + 0.5, max_y + 0.5, 0.02);
  return world;
}

bool Inside(double value, double lo, double hi) { return value > lo && value < hi; }

// A 6 × 4 × 3 m room whose base may stand only in a 1 m square around (1, 2): one viewpoint at (1, 2, 1.4). A 5 cm
// thick plate at x ∈ [3, 3.05], y ∈ [1.5, 2.5], z ∈ [0.9, 1.9] shades part of the far wall x = 6.
sim::World OccluderWorld() {
  sim::World world = EmptyWorld(6, 4);
  AddRoom(world.mesh, 0, 0, 6, 4, 3);
  sim::AddBox(world.mesh, V(3.0, 1.5, 0.9), V(3.05, 2.5, 1.9), sim::SurfaceClass::kFurniture, true, true);
  world.floor.Mark(0.5, 1.5, 1.5, 2.5, true);
  world.default_start = {1.0, 2.0, 0.0};
  return world;
}

TEST(Visibility, ASampleBehindAnOccluderIsNotVisible) {
  const sim::World world = OccluderWorld();
  const VisibilitySettings settings;
  const auto viewpoints = ReachableViewpoints(world, settings);
  ASSERT_EQ(viewpoints.size(), 1u);
  const V viewpoint = viewpoints.front();
  EXPECT_LT((viewpoint - V(1, 2, 1.4)).norm(), 0.02);

  const SampledSurface surface_samples = SampleSurfaceWithNormals(world.mesh, 0.05);
  const auto& samples = surface_samples.samples;
  const sim::RayCaster caster(world.mesh);
  const auto visible = VisibleSamples(caster, surface_samples, viewpoints, settings);
  int shaded = 0, lit = 0, back = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const V& p = samples[i].point;
    if (samples[i].surface_class == sim::SurfaceClass::kFurniture && std::abs(p.x() - 3.05) < 1e-9) {
      EXPECT_FALSE(visible[i]) << "the plate's back face at " << p.transpose();
      ++back;
      continue;
    }
    if (std::abs(p.x() - 6.0) > 1e-9) continue;
    // Where the ray from the viewpoint to the far wall sample crosses the plate's front plane x = 3, and its back.
    const double margin = 0.05;
    bool through = true, clear = false;
    for (double x : {3.0, 3.05}) {
      const V crossing = viewpoint + (x - viewpoint.x()) / (p.x() - viewpoint.x()) * (p - viewpoint);
      through = through && Inside(crossing.y(), 1.5 + margin, 2.5 - margin) &&
                Inside(crossing.z(), 0.9 + margin, 1.9 - margin);
      clear = clear || !Inside(crossing.y(), 1.5 - margin, 2.5 + margin) ||
              !Inside(crossing.z(), 0.9 - margin, 1.9 + margin);
    }
    if (through) {
      EXPECT_FALSE(visible[i]) << "shaded wall sample at " << p.transpose();
      ++shaded;
    } else if (clear) {
      EXPECT_TRUE(visible[i]) << "wall sample in plain view at " << p.transpose();
      ++lit;
    }
  }
  // The shadow on the wall is about 2 × 2 m of the 4 × 3 m wall (twice the plate, the wall being twice as far).
  EXPECT_GT(shaded, 800);
  EXPECT_GT(lit, 1500);
  EXPECT_GT(back, 100);
}

TEST(Visibility, CoverageOfTheVisibleSurfaceCountsOnlyWhatCanBeSeen) {
  const sim::World world = OccluderWorld();
  const SampledSurface surface_samples = SampleSurfaceWithNormals(world.mesh, 0.05);
  const auto& samples = surface_samples.samples;
  const VisibleSurface surface = ComputeVisibleSurface(world, surface_samples);
  // Scan exactly what is visible: every visible sample is covered, nothing else is.
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (surface.visible[i]) points.push_back(samples[i].point);
  }
  const auto covered = CoveredSamples(samples, points, 0.02);
  const CoverageResult all = TallyCoverage(samples, covered);
  const CoverageResult visible = TallyCoverage(samples, covered, surface.visible);
  EXPECT_NEAR(visible.overall.share(), 1.0, 1e-9);
  EXPECT_LT(all.overall.share(), 0.95);
  EXPECT_NEAR(all.overall.covered_m2, visible.overall.total_m2, 0.05 * visible.overall.total_m2);
}

// The simulated scanner and the visibility test are separate code: what a scan from the viewpoint covers must be
// what the visibility test calls visible (up to samples within the coverage distance of a visible edge).
TEST(Visibility, WhatTheSimulatedScannerCoversIsVisible) {
  const sim::World world = OccluderWorld();
  const SampledSurface surface_samples = SampleSurfaceWithNormals(world.mesh, 0.05);
  const auto& samples = surface_samples.samples;
  const VisibleSurface surface = ComputeVisibleSurface(world, surface_samples);
  ASSERT_EQ(surface.viewpoints.size(), 1u);
  const sim::RayCaster caster(world.mesh);
  sim::SimScanner scanner(
      caster, [] { return Eigen::Isometry3d::Identity(); }, 1);
  drivers::ScanSettings settings;  // full field of view, 0.6–70 m, 0.25° steps
  const Eigen::Isometry3d pose(Eigen::Translation3d(surface.viewpoints.front()));
  const drivers::Scan scan = scanner.CaptureAt(pose, settings);
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : scan.points.points) points.push_back(pose * p);
  const auto covered = CoveredSamples(samples, points, 0.02);
  double covered_m2 = 0, covered_invisible_m2 = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!covered[i]) continue;
    covered_m2 += samples[i].area_m2;
    if (!surface.visible[i]) covered_invisible_m2 += samples[i].area_m2;
  }
  std::printf("one scan covers %.2f m2 of %.2f m2 visible; %.4f m2 of it is called invisible\n", covered_m2,
              TallyCoverage(samples, covered, surface.visible).overall.total_m2, covered_invisible_m2);
  EXPECT_GT(covered_m2, 40.0);
  EXPECT_LT(covered_invisible_m2, 0.005 * covered_m2);
}

// Two 4 × 4 m rooms side by side (x ∈ [0, 4] and [4.2, 8.2]), joined by a corridor of `corridor_width_m` through
// the wall; a duct hangs in the first room.
sim::World TwoRoomsWithCorridor(double corridor_width_m) {
  sim::World world = EmptyWorld(8.2, 4);
  AddRoom(world.mesh, 0, 0, 4, 4, 3);
  AddRoom(world.mesh, 4.2, 0, 8.2, 4, 3);
  sim::AddBox(world.mesh, V(1.0, 1.8, 2.4), V(3.0, 2.2, 2.7), sim::SurfaceClass::kDuct, true, true);
  world.floor.Mark(0, 0, 4, 4, true);
  world.floor.Mark(4.2, 0, 8.2, 4, true);
  if (corridor_width_m > 0) world.floor.Mark(3.9, 2 - corridor_width_m / 2, 4.3, 2 + corridor_width_m / 2, true);
  world.default_start = {1.0, 1.0, 0.0};
  return world;
}

TEST(Viewpoints, OnlyWhatTheBaseFitsThroughIsReachable) {
  const VisibilitySettings settings;  // the base needs 2 × (0.365 / 2 + 0.03) = 0.425 m
  for (const auto& [width, second_room] : {std::pair{0.0, false}, {0.40, false}, {0.60, true}}) {
    const auto viewpoints = ReachableViewpoints(TwoRoomsWithCorridor(width), settings);
    int in_second = 0;
    for (const V& v : viewpoints) {
      EXPECT_NEAR(v.z(), 1.4, 1e-12);
      in_second += v.x() > 4.2 ? 1 : 0;
    }
    EXPECT_EQ(in_second > 0, second_room) << "corridor " << width << " m";
    // The 1 m viewpoint cells start at the floor grid's origin (−0.5, −0.5), so a 4 × 4 m room touches 5 × 5 of them,
    // each with room for the base; the two rooms share the column of cells x ∈ [3.5, 4.5).
    EXPECT_EQ(viewpoints.size(), second_room ? 45u : 25u);
  }
}

TEST(Visibility, UnreachableRoomsAndTheTopOfADuctAreNotVisible) {
  const sim::World world = TwoRoomsWithCorridor(0.0);
  const SampledSurface surface_samples = SampleSurfaceWithNormals(world.mesh, 0.05);
  const auto& samples = surface_samples.samples;
  const VisibleSurface surface = ComputeVisibleSurface(world, surface_samples);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const V& p = samples[i].point;
    if (p.x() > 4.1) {
      EXPECT_FALSE(surface.visible[i]) << "a sample in the closed room at " << p.transpose();
    } else if (samples[i].surface_class == sim::SurfaceClass::kDuct) {
      // Within the hit tolerance of an edge a ray may end on the neighbouring face: judge the faces' interiors.
      if (!Inside(p.x(), 1.03, 2.97) || !Inside(p.y(), 1.83, 2.17)) continue;
      if (std::abs(p.z() - 2.7) < 1e-9) {
        EXPECT_FALSE(surface.visible[i]) << "the duct's top at " << p.transpose();
      } else if (std::abs(p.z() - 2.4) < 1e-9) {
        EXPECT_TRUE(surface.visible[i]) << "the duct's bottom at " << p.transpose();
      }
    } else if (samples[i].surface_class == sim::SurfaceClass::kWall) {
      EXPECT_TRUE(surface.visible[i]) << "a wall of the open room at " << p.transpose();
    }
  }
}

TEST(Visibility, SerialAndParallelAgree) {
  const sim::World world = TwoRoomsWithCorridor(0.6);
  const SampledSurface surface_samples = SampleSurfaceWithNormals(world.mesh, 0.1);
  const VisibilitySettings settings;
  const auto viewpoints = ReachableViewpoints(world, settings);
  const sim::RayCaster caster(world.mesh);
  EXPECT_EQ(VisibleSamples(caster, surface_samples, viewpoints, settings),
            VisibleSamplesSerial(caster, surface_samples, viewpoints, settings));
}

TEST(Visibility, RangeAndFieldOfViewLimitWhatIsSeen) {
  sim::TriangleMesh mesh;
  sim::AddQuad(mesh, V(-5, -5, 0), V(10, 0, 0), V(0, 10, 0), sim::SurfaceClass::kFloor);
  const sim::RayCaster caster(mesh);
  VisibilitySettings settings;
  const V viewpoint(0, 0, 1.4);
  const V up(0, 0, 1);
  // Straight down is −90°, outside the −60° limit; 1.4 / tan 60° = 0.81 m out is the nearest visible floor.
  EXPECT_FALSE(Sees(caster, viewpoint, V(0.5, 0, 0), up, settings));
  EXPECT_TRUE(Sees(caster, viewpoint, V(0.9, 0, 0), up, settings));
  settings.max_range_m = 3.0;
  EXPECT_FALSE(Sees(caster, viewpoint, V(4.0, 0, 0), up, settings));
  settings.fov_min_deg = -90;
  settings.min_range_m = 1.5;
  EXPECT_FALSE(Sees(caster, viewpoint, V(0, 0, 0), up, settings));
  settings.min_range_m = 0.6;
  EXPECT_TRUE(Sees(caster, viewpoint, V(0, 0, 0), up, settings));
  // From below, the floor shows its back: the inside of a solid, never seen.
  EXPECT_FALSE(Sees(caster, V(0, 0, -1.4), V(0, 0, 0), up, settings));
}

TEST(SampledSurface, SameSamplesAsTheSimulatorsSamplerWithNormals) {
  const sim::World world = TwoRoomsWithCorridor(0.6);
  const auto plain = sim::SampleSurface(world.mesh, 0.05);
  const SampledSurface with_normals = SampleSurfaceWithNormals(world.mesh, 0.05);
  ASSERT_EQ(with_normals.samples.size(), plain.size());
  ASSERT_EQ(with_normals.normals.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    ASSERT_EQ(with_normals.samples[i].point, plain[i].point);
    ASSERT_EQ(with_normals.samples[i].area_m2, plain[i].area_m2);
    const sim::SurfaceClass surface_class = plain[i].surface_class;
    if (surface_class == sim::SurfaceClass::kFloor) {
      EXPECT_EQ(with_normals.normals[i], V(0, 0, 1));
    } else if (surface_class == sim::SurfaceClass::kCeiling) {
      EXPECT_EQ(with_normals.normals[i], V(0, 0, -1));
    } else if (surface_class == sim::SurfaceClass::kWall && std::abs(plain[i].point.x()) < 1e-9) {
      EXPECT_EQ(with_normals.normals[i], V(1, 0, 0));  // the wall x = 0 faces into the room
    }
  }
}

}  // namespace
}  // namespace vantage::eval
