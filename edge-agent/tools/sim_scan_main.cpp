// vantage-sim-scan: one simulated scan in a built-in world, timed; optionally written as PLY (scanner frame).
#include <chrono>
#include <cstdio>

#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/pose.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/wire/ply.hpp"

int main(int argc, char** argv) {
  const vantage::Flags flags(argc, argv, "vantage-sim-scan: time one simulated TLS scan",
                             {{"world", "two_rooms", "world", ""},
                              {"seed", "1", "seed", ""},
                              {"step-deg", "0.25", "horizontal and vertical step", ""},
                              {"repeat", "3", "scans to time", ""},
                              {"out", "", "PLY file for the last scan (scanner frame); empty: none", ""}});
  using Clock = std::chrono::steady_clock;
  const auto build_start = Clock::now();
  const vantage::sim::World world = vantage::sim::MakeWorld(flags.Get("world"), flags.GetInt("seed"));
  const vantage::sim::RayCaster caster(world.mesh);
  const double build_s = std::chrono::duration<double>(Clock::now() - build_start).count();
  const auto& start = world.default_start;
  vantage::sim::SimScanner scanner(
      caster, [&] { return vantage::PlanarPose(start.x, start.y, start.yaw_rad); }, flags.GetInt("seed"));
  vantage::drivers::ScanSettings settings;
  settings.horizontal_step_deg = settings.vertical_step_deg = flags.GetDouble("step-deg");
  const std::size_t rays = vantage::sim::SweepDirections(settings).size();
  std::printf("world %s: %zu triangles, scene built in %.3f s; %zu rays per scan\n", world.name.c_str(),
              world.mesh.triangle_count(), build_s, rays);
  vantage::drivers::Scan scan;
  for (long i = 0; i < flags.GetInt("repeat"); ++i) {
    const auto scan_start = Clock::now();
    scan = scanner.Capture(settings);
    const double scan_s = std::chrono::duration<double>(Clock::now() - scan_start).count();
    std::printf("scan %ld: %zu points in %.3f s = %.2f M rays/s (including noise and intensity)\n", i + 1,
                scan.points.size(), scan_s, static_cast<double>(rays) / scan_s / 1e6);
  }
  // The ray casting alone, without building the point cloud.
  const auto directions = vantage::sim::SweepDirections(settings);
  const auto cast_start = Clock::now();
  const auto hits = caster.CastFan(Eigen::Vector3d(start.x, start.y, settings.scanner_height_m), directions, 70.0);
  const double cast_s = std::chrono::duration<double>(Clock::now() - cast_start).count();
  std::size_t hit_count = 0;
  for (const auto& hit : hits) hit_count += hit.hit ? 1 : 0;
  std::printf("ray casting alone: %zu of %zu rays hit in %.3f s = %.2f M rays/s\n", hit_count, hits.size(), cast_s,
              static_cast<double>(hits.size()) / cast_s / 1e6);
  if (!flags.Get("out").empty())
    vantage::WritePly(flags.Get("out"), scan.points, "vantage simulated scan, scanner frame");
  return 0;
}
