// sim_bench: what the built-in worlds are made of, and how fast the simulated TLS sweeps them.
//   sim_bench [world for the TLS table, default lab] [repeats, default 3]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <thread>

#include "drivers/scan_presets.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_lidar.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/geometry/pose.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void WorldTable() {
  using vantage::sim::ClassGroup;
  std::printf("%-10s %9s %8s %8s %8s %8s %8s %8s %8s %8s\n", "world", "triangles", "build_s", "floor_m2", "free_m2",
              "total_m2", "struct", "mep", "furn", "door_win");
  for (const char* name : {"two_rooms", "lab", "basement", "narrow", "hall"}) {
    const auto start = Clock::now();
    const vantage::sim::World world = vantage::sim::MakeWorld(name, 1);
    const double build_s = Seconds(start);
    std::map<ClassGroup, double> group_area;
    double floor_area = 0;
    for (std::size_t t = 0; t < world.mesh.triangle_count(); ++t) {
      const double area = vantage::sim::TriangleArea(world.mesh, t);
      group_area[vantage::sim::GroupOf(world.mesh.classes[t])] += area;
      if (world.mesh.classes[t] == vantage::sim::SurfaceClass::kFloor) floor_area += area;
    }
    const double cell = world.floor.resolution_m * world.floor.resolution_m;
    std::printf("%-10s %9zu %8.3f %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f\n", name, world.mesh.triangle_count(),
                build_s, floor_area, static_cast<double>(world.floor.FreeCount()) * cell,
                vantage::sim::TotalArea(world.mesh), group_area[ClassGroup::kStructural], group_area[ClassGroup::kMep],
                group_area[ClassGroup::kFurniture], group_area[ClassGroup::kDoorWindow]);
  }
}

// The machine is shared: the 1-minute load average says how much of it the figures below had.
std::string LoadAverage() {
  std::FILE* file = std::fopen("/proc/loadavg", "r");
  if (!file) return "unknown";
  char buffer[64] = {};
  const bool read = std::fgets(buffer, sizeof buffer, file) != nullptr;
  std::fclose(file);
  std::string text = read ? buffer : "unknown";
  return text.substr(0, text.find(' '));
}

void ScannerTable(const std::string& world_name, int repeats) {
  const vantage::sim::World world = vantage::sim::MakeWorld(world_name, 1);
  const vantage::sim::RayCaster caster(world.mesh);
  const auto& start = world.default_start;
  const Eigen::Isometry3d base = vantage::PlanarPose(start.x, start.y, start.yaw_rad);
  std::printf("\nTLS in %s from (%.2f, %.2f) at 1.4 m, %u hardware threads, best of %d, load average %s\n",
              world_name.c_str(), start.x, start.y, std::thread::hardware_concurrency(), repeats,
              LoadAverage().c_str());
  // cast: CastFan alone; first: the first capture of a fresh scanner (its scratch memory is new); capture: the best
  // later one, as a mission's scanner sweeps again and again; cpu: CPU seconds of that capture, all threads.
  std::printf("%-6s %9s %10s %10s %6s %8s %8s %8s %8s %8s %9s %9s\n", "preset", "step_deg", "rays", "points", "sim_s",
              "cast_s", "Mrays/s", "first_s", "capt_s", "cpu_s", "Mrays/s", "Mrays/cpu");
  using vantage::drivers::ResolutionPreset;
  for (ResolutionPreset preset :
       {ResolutionPreset::kOneThirtySecond, ResolutionPreset::kOneSixteenth, ResolutionPreset::kOneEighth}) {
    const vantage::drivers::ScanSettings settings = vantage::drivers::WithPreset({}, preset);
    const auto directions = vantage::sim::SweepDirections(settings);
    const Eigen::Vector3d origin(start.x, start.y, settings.scanner_height_m);
    double cast_s = 1e9, first_s = 0, capture_s = 1e9, cpu_s = 0;
    vantage::drivers::Scan scan;
    vantage::sim::SimScanner scanner(
        caster, [&] { return base; }, 1);
    for (int r = 0; r <= repeats; ++r) {
      auto t0 = Clock::now();
      const auto hits = caster.CastFan(origin, directions, settings.max_range_m);
      cast_s = std::min(cast_s, Seconds(t0));
      const std::clock_t cpu0 = std::clock();
      t0 = Clock::now();
      scan = scanner.Capture(settings);
      const double seconds = Seconds(t0);
      if (r == 0) {
        first_s = seconds;
      } else if (seconds < capture_s) {
        capture_s = seconds;
        cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
      }
    }
    const double rays = static_cast<double>(directions.size());
    std::printf("%-6s %9.6f %10zu %10zu %6.0f %8.3f %8.2f %8.3f %8.3f %8.3f %9.2f %9.2f\n",
                vantage::drivers::PresetName(preset), settings.horizontal_step_deg, directions.size(),
                scan.points.size(), scan.duration_s, cast_s, rays / cast_s / 1e6, first_s, capture_s, cpu_s,
                rays / capture_s / 1e6, rays / cpu_s / 1e6);
  }
}

// The other sensors on the same world and pose: a thermal shot and a lidar revolution, best of `repeats`.
void SensorTable(const std::string& world_name, int repeats) {
  const vantage::sim::World world = vantage::sim::MakeWorld(world_name, 1);
  const vantage::sim::RayCaster caster(world.mesh);
  const auto& start = world.default_start;
  const Eigen::Isometry3d scanner_pose =
      vantage::PlanarPose(start.x, start.y, start.yaw_rad) * Eigen::Translation3d(0, 0, 1.4);
  vantage::sim::SimThermalCamera camera(
      world, caster, [&] { return scanner_pose; }, 1);
  vantage::sim::SimLidar lidar(
      caster, [&](double) { return scanner_pose; }, 1);
  double shot_s = 1e9, frame_s = 1e9;
  std::size_t pixels = 0, returns = 0;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = Clock::now();
    pixels = camera.Shoot(0.0, 0.0).kelvin.size();
    shot_s = std::min(shot_s, Seconds(t0));
    t0 = Clock::now();
    returns = lidar.NextFrame().points.size();
    frame_s = std::min(frame_s, Seconds(t0));
  }
  std::printf("\nother sensors in %s (%zu thermal lines and spots), load average %s\n", world_name.c_str(),
              world.thermal.lines.size() + world.thermal.spots.size(), LoadAverage().c_str());
  std::printf("thermal shot: %zu pixels in %.3f s (%.1f shots/s)\n", pixels, shot_s, 1.0 / shot_s);
  std::printf("lidar revolution: %zu returns in %.4f s (%.0f revolutions/s, the sensor makes 10)\n", returns, frame_s,
              1.0 / frame_s);
}

}  // namespace

int main(int argc, char** argv) {
  WorldTable();
  ScannerTable(argc > 1 ? argv[1] : "lab", argc > 2 ? std::stoi(argv[2]) : 3);
  SensorTable(argc > 1 ? argv[1] : "lab", argc > 2 ? std::stoi(argv[2]) : 3);
  return 0;
}
