// plane_map_bench: the parametric expression map (wall-climbing paper III.B) on whole simulated missions. Per world:
// the mission the product's NBV defaults plan (true poses: this measures the plane map, not registration), every
// scan fed to thermal_model::PlaneMap with its default settings as the service feeds it (scanner-frame points and
// the scan's pose, one AddScan per scan, each timed); the final planes scored against the mesh's ground-truth planes
// (eval/plane_indexes.hpp: the paper's dc, dv, a, and the labelled area, boundary error and false planes); and PCL's
// pipeline on the combined cloud as the baseline row, timed as one whole rebuild (what it would cost per scan).
// Run by hand (minutes): plane_map_bench --worlds=lab,basement --seeds=1

#include <chrono>
#include <ctime>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench_rows.hpp"
#include "pcl_plane_pipeline.hpp"
#include "plane_scoring.hpp"
#include "support/sim_mission.hpp"
#include "vantage/geometry/point_cloud_ops.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/thermal_model/plane_map.hpp"

namespace vantage::bench {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

// The world's name in the table: a mesh file by its stem.
std::string ShortName(const std::string& world) {
  const std::size_t slash = world.find_last_of('/');
  const std::string file = slash == std::string::npos ? world : world.substr(slash + 1);
  return file.substr(0, file.find('.'));
}

// What a mission left for the methods to work on.
struct MissionRecord {
  int scans = 0;
  std::vector<Eigen::Vector3f> combined;           // every scan in the mission frame, for the baseline
  std::vector<Eigen::Vector3d> scanner_origins;    // where each scan was taken
  std::vector<double> update_s;                    // the plane map's AddScan, per scan
  std::vector<thermal_model::Plane> final_planes;  // the plane map's planes after the last scan
};

MissionRecord RunMission(const sim::World& world, std::uint64_t seed, std::uint32_t max_scans) {
  const sim::RayCaster caster(world.mesh);
  nbv::testing::SimMissionSettings settings;
  settings.max_scans = max_scans;
  settings.planner.common.random_seed = seed;
  settings.scanner_seed = seed;
  thermal_model::PlaneMap map;  // the defaults the service uses
  MissionRecord record;
  nbv::testing::RunSimMission(world, caster, settings, [&](nbv::testing::SimStep& step) {
    // The scan as the service receives it: points in the scanner frame and the scanner's pose in the mission frame.
    const Eigen::Isometry3d base = Eigen::Translation3d(step.pose.x, step.pose.y, 0.0) *
                                   Eigen::AngleAxisd(step.pose.yaw_rad, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d scanner_pose = drivers::ScannerPoseOnBase(base, settings.scan.scanner_height_m);
    const PointCloud scanner_points = Transformed(step.world_points, scanner_pose.inverse());
    const Clock::time_point start = Clock::now();
    // The process's CPU time too: on a shared, loaded machine it varies far less than the wall clock.
    const std::clock_t cpu_start = std::clock();
    const thermal_model::PlaneUpdateStats stats =
        map.AddScan(fmt::format("scan-{:03d}", step.scan), scanner_pose, scanner_points);
    record.update_s.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    const double cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    record.scans = step.scan;
    record.scanner_origins.push_back(scanner_pose.translation());
    record.combined.reserve(record.combined.size() + step.world_points.size());
    for (const Eigen::Vector3d& point : step.world_points.points) record.combined.push_back(point.cast<float>());
    std::printf(
        "  %s scan %2d: %zu points, update %.3f s, CPU %.3f s (filter %.3f, normals %.3f, growing %.3f, fitting %.3f, merging "
        "%.3f, outline %.3f, labels %.3f), %zu planes (%zu changed), %zu voxels\n",
        world.name.c_str(), step.scan, step.world_points.size(), record.update_s.back(), cpu_s, stats.filter_s,
        stats.normals_s, stats.growing_s, stats.fitting_s, stats.merging_s, stats.outline_s, stats.labels_s,
        stats.planes, stats.planes_changed, stats.voxels);
    std::fflush(stdout);
    step.world_points = {};
  });
  record.final_planes = map.Planes();
  return record;
}

}  // namespace
}  // namespace vantage::bench

int main(int argc, char** argv) {
  using namespace vantage;
  using namespace vantage::bench;
  const Flags flags(argc, argv,
                    "plane_map_bench: the plane map's precision and update time on whole simulated missions, with "
                    "PCL's pipeline as the baseline",
                    {
                        FlagSpec{"worlds", "lab,basement,hall,narrow,tests/data/worlds/office_wing.obj",
                                 "comma-separated sim worlds or mesh files", ""},
                        FlagSpec{"seeds", "1", "comma-separated world seeds", ""},
                        FlagSpec{"max-scans", "30", "scan cap per mission", ""},
                        FlagSpec{"min-area", "1.0", "smallest ground-truth plane counted, m2", ""},
                        FlagSpec{"baseline", "1", "run PCL's pipeline on the combined cloud too", ""},
                        FlagSpec{"detail", "0", "print every judged ground-truth plane and every false plane", ""},
                        FlagSpec{"csv", "", "also write the rows as CSV to this file", ""},
                        FlagSpec{"json", "", "also write the rows as JSON to this file", ""},
                    });
  const double min_area_m2 = flags.GetDouble("min-area");
  const bool detail = flags.GetBool("detail");
  std::vector<MethodRow> rows;
  for (const std::string& world_name : Split(flags.Get("worlds"))) {
    for (const std::string& seed_text : Split(flags.Get("seeds"))) {
      const std::uint64_t seed = std::stoull(seed_text);
      const sim::World world = sim::MakeWorld(world_name, seed);
      std::printf("# %s seed %lu\n", world_name.c_str(), static_cast<unsigned long>(seed));
      const MissionRecord mission = RunMission(world, seed, static_cast<std::uint32_t>(flags.GetInt("max-scans")));
      const PlaneTruth truth = MakePlaneTruth(world, mission.combined, min_area_m2);

      MethodRow row;
      row.world = ShortName(world_name);
      row.seed = seed;
      row.scans = mission.scans;
      row.method = "plane map";
      row.update_s = SpreadOf(mission.update_s);
      for (const double seconds : mission.update_s) row.total_s += seconds;
      ScoreInto(truth, mission.final_planes, row, detail);
      rows.push_back(row);

      if (flags.GetBool("baseline")) {
        const PclPipelineResult baseline = RunPclPlanePipeline(mission.combined, mission.scanner_origins,
                                                               PclSettingsFrom(thermal_model::PlaneMapSettings{}));
        std::printf(
            "  PCL: %zu voxels, %zu regions, %zu planes in %.2f s (voxel %.2f, outliers %.2f, normals %.2f, regions "
            "%.2f, RANSAC + projection + hull %.2f)\n",
            baseline.voxels, baseline.regions, baseline.planes.size(), baseline.timings.total_s,
            baseline.timings.voxel_s, baseline.timings.outliers_s, baseline.timings.normals_s,
            baseline.timings.regions_s, baseline.timings.polygons_s);
        MethodRow pcl_row = row;
        pcl_row.method = "PCL baseline";
        pcl_row.update_s = SpreadOf({baseline.timings.total_s});
        pcl_row.total_s = baseline.timings.total_s;
        ScoreInto(truth, LabelBaseline(baseline.planes), pcl_row, detail);
        rows.push_back(pcl_row);
      }
      PrintTable(rows, min_area_m2);
    }
  }
  if (!flags.Get("csv").empty()) WriteCsv(rows, flags.Get("csv"));
  if (!flags.Get("json").empty()) WriteJson(rows, flags.Get("json"));
  return 0;
}
