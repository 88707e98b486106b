// nbv_mission_bench: whole simulated missions (sim world -> simulated scan at the true pose -> occupancy map -> plan
// -> drive the planned path -> ...), per world, planner strategy and seed. Prints the headline table (scans, coverage
// of the visible surface per class group, path length, planning and insertion times per phase) and writes a CSV of
// coverage against scans. Run by hand: nbv_mission_bench --worlds=lab --strategies=vantage,bimbot,random --seeds=1,2,3
// On basement and the generated buildings (gen:SEED) it also measures what the simulated thermal camera's shots of each
// scan sensed of every room's structural surface and which doors the robot drove through, and sets the planners beside
// MoPATD's figures: nbv_mission_bench --worlds=basement --strategies=nbts,vantage --seeds=1

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "basement_rooms.hpp"
#include "eval/coverage.hpp"
#include "eval/sampled_surface.hpp"
#include "eval/visibility.hpp"
#include "generated_rooms.hpp"
#include "sim/mesh_io/surface_sampling.hpp"
#include "sim/worlds/generated_building.hpp"
#include "support/sim_mission.hpp"
#include "thermal_coverage.hpp"
#include "vantage/nbv/candidate_scoring.hpp"
#include "vantage/nbv/connectivity.hpp"
#include "vantage/nbv/strategy.hpp"
#include "vantage/rpc/flags.hpp"

namespace vantage {
namespace {

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

constexpr int kStructural = static_cast<int>(sim::ClassGroup::kStructural);
constexpr int kMep = static_cast<int>(sim::ClassGroup::kMep);
constexpr int kFurniture = static_cast<int>(sim::ClassGroup::kFurniture);

struct Timing {
  double sum = 0.0, max = 0.0;
  int count = 0;
  void Add(double value) {
    sum += value;
    max = std::max(max, value);
    ++count;
  }
  std::string Text() const { return count == 0 ? "-" : fmt::format("{:.2f}/{:.2f}", sum / count, max); }
};

struct RunSummary {
  std::string world, strategy;
  std::uint64_t seed = 0;
  int scans = 0, structural_scans = 0;
  eval::CoverageResult visible, all;
  double path_m = 0.0;
  Timing plan_coarse, plan_fine, insert_coarse, insert_fine;
  int target_scan = 0;  // first scan with >= 95 % structural and >= 90 % MEP of the visible surface; 0 = never
  int collisions = 0;   // path samples where the footprint would touch the ground truth
  std::string stop_reason;
  // Per room of a world whose outlines the bench knows (basement): visible-surface coverage, scans taken inside, and
  // whether the driven path entered it (it can only get there through a door).
  std::vector<eval::CoverageResult> room_coverage;
  std::vector<int> room_scans;
  std::vector<std::uint8_t> room_entered;
  int rooms_target_scan = 0;  // first scan with >= 90 % structural in every room; 0 = never
  // Thermal: per room the share of its visible structural surface the thermal camera's shots sensed, the first scan
  // with >= 90 % in every room, and per open door of the world whether the driven path went through it.
  std::vector<double> room_thermal;
  int rooms_thermal_scan = 0;
  std::vector<std::uint8_t> door_passed;
  std::vector<std::string> room_names, door_names;
  double plan_total_s = 0.0;
};

std::string CandidateText(const nbv::ScoredCandidate& c) {
  return fmt::format(
      "({:.2f}, {:.2f}) score {:.1f} value {:.1f} = surface {:.1f} + unknown {:.1f}, gain {}, overlap {:.2f}, "
      "path {:.1f} m",
      c.xy.x(), c.xy.y(), c.score, c.value, c.surface_gain, c.unknown_gain, c.gain, c.expected_overlap,
      c.path_length_m);
}

// Diagnostics: the best candidate the planner could have chosen inside a probe rectangle (every reachable clear cell
// there, scored as the planner scores its candidates), to see why a region (a room behind a door) is not chosen.
void PrintProbe(const nbv::OccupancyMap& map, const nbv::NbvPlan& plan, const nbv::NbvSettings& settings,
                const drivers::Waypoint& pose, const std::vector<double>& rect) {
  const nbv::VoxelGrid voxels = map.Snapshot(plan.region_of_interest);
  const nbv::Grid2D& grid = plan.grid;
  const auto start = nbv::StartCell(grid, {pose.x, pose.y}, settings.start_search_radius_m);
  if (!start) return;
  const nbv::DistanceField field = nbv::Dijkstra(grid, *start, settings.narrow_cost_factor);
  const std::unique_ptr<nbv::PlanningStrategy> strategy = nbv::MakeStrategy(settings);
  nbv::NbvPlan prepared;
  strategy->Prepare(voxels, map.Viewpoints(), prepared);
  const nbv::ScoringContext context{voxels, grid, field, {pose.x, pose.y}, settings};
  strategy->Locate(context, prepared);
  std::vector<std::size_t> cells;
  std::size_t traversable = 0;
  for (std::size_t i = 0; i < grid.cell_count(); ++i) {
    const Eigen::Vector2d xy = grid.CentreOf(grid.CellOf(i));
    if (xy.x() < rect[0] || xy.y() < rect[1] || xy.x() > rect[2] || xy.y() > rect[3]) continue;
    if (field.distance_m[i] == nbv::DistanceField::kUnreachable) continue;
    ++traversable;
    if (grid.clear[i] != 0) cells.push_back(i);
  }
  std::vector<nbv::ScoredCandidate> scored = strategy->Score(context, cells);
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  std::printf("    probe: %zu reachable cells, %zu clear%s\n", traversable, cells.size(),
              scored.empty() ? "" : (", best " + CandidateText(scored.front())).c_str());
}

int RoomOf(const std::vector<nbv::bench::RoomOutline>& rooms, double x_m, double y_m) {
  for (std::size_t r = 0; r < rooms.size(); ++r)
    if (rooms[r].Contains(x_m, y_m, 0.0)) return static_cast<int>(r);
  return -1;
}

}  // namespace
}  // namespace vantage

int main(int argc, char** argv) {
  using namespace vantage;
  using vantage::FlagSpec;
  const Flags flags(
      argc, argv, "nbv_mission_bench: whole simulated NBV missions per world, strategy and seed",
      {
          FlagSpec{"worlds", "lab", "comma-separated sim worlds", ""},
          FlagSpec{"strategies", "vantage,bimbot,random", "comma-separated planner strategies", ""},
          FlagSpec{"seeds", "1,2,3", "comma-separated world seeds", ""},
          FlagSpec{"max-scans", "30", "scan cap per mission", ""},
          FlagSpec{"step-deg", "0.25", "scanner angular step (horizontal and vertical)", ""},
          FlagSpec{"sample-spacing", "0.03", "ground-truth surface sample spacing, m", ""},
          FlagSpec{"mep", "1", "run the MEP phase after the structural one", ""},
          FlagSpec{"csv", "nbv_coverage.csv", "coverage-vs-scans CSV to write", ""},
          FlagSpec{"detail", "0", "per step: where the planning time went and the top candidates", ""},
          FlagSpec{"probe", "", "x0,y0,x1,y1: per step, the best candidate in this rectangle", ""},
          FlagSpec{"thermal-stride", "4",
                   "basement: every n-th visible structural sample is checked against the thermal shots", ""},
      });
  nbv::testing::SimMissionSettings settings;
  settings.max_scans = static_cast<std::uint32_t>(flags.GetInt("max-scans"));
  settings.scan.horizontal_step_deg = settings.scan.vertical_step_deg = flags.GetDouble("step-deg");
  settings.planner.mep_phase = flags.GetInt("mep") != 0;

  std::ofstream csv(flags.Get("csv"));
  csv << "world,strategy,seed,scan,phase,structural_visible,mep_visible,furniture_visible,overall_visible,"
         "structural_all,mep_all,path_m,plan_s,insert_s,plan_resolution_m,stop\n";
  std::vector<RunSummary> runs;
  for (const std::string& world_name : Split(flags.Get("worlds"))) {
    for (const std::string& seed_text : Split(flags.Get("seeds"))) {
      const std::uint64_t seed = std::stoull(seed_text);
      const sim::World world = sim::MakeWorld(world_name, seed);
      const sim::RayCaster caster(world.mesh);
      const eval::SampledSurface surface =
          eval::SampleSurfaceWithNormals(world.mesh, flags.GetDouble("sample-spacing"));
      const std::vector<sim::SurfaceSample>& samples = surface.samples;
      auto visible_start = std::chrono::steady_clock::now();
      eval::VisibilitySettings visibility;
      visibility.scanner_height_m = settings.scan.scanner_height_m;
      const eval::VisibleSurface visible = eval::ComputeVisibleSurface(world, surface, visibility);
      std::printf("# %s seed %lu: %zu samples, %zu viewpoints for the visible surface (%.1f s)\n", world_name.c_str(),
                  static_cast<unsigned long>(seed), samples.size(), visible.viewpoints.size(),
                  nbv::testing::SecondsSince(visible_start));
      std::vector<nbv::bench::RoomOutline> rooms;
      std::vector<nbv::bench::DoorOutline> doors;
      if (world_name == "basement") {
        rooms = nbv::bench::CorridorBuildingRooms();
        doors = nbv::bench::CorridorBuildingOpenDoors();
      } else if (const std::optional<std::uint64_t> building = sim::GeneratedWorldSeed(world_name)) {
        const sim::GeneratedPlan plan = sim::PlanGeneratedBuilding({}, *building);
        rooms = nbv::bench::GeneratedBuildingRooms(plan);
        doors = nbv::bench::GeneratedBuildingOpenDoors(plan);
      }
      std::vector<std::vector<std::uint8_t>> room_masks(rooms.size(), std::vector<std::uint8_t>(samples.size(), 0));
      for (std::size_t r = 0; r < rooms.size(); ++r)
        for (std::size_t i = 0; i < samples.size(); ++i)
          room_masks[r][i] = visible.visible[i] && rooms[r].Contains(samples[i].point.x(), samples[i].point.y(), 0.05);
      // The thermal ground truth on a thinned set of each room's visible structural samples (area-weighted shares).
      const std::size_t thermal_stride = static_cast<std::size_t>(std::max(1L, flags.GetInt("thermal-stride")));
      std::vector<std::vector<std::uint8_t>> thermal_masks(rooms.size(), std::vector<std::uint8_t>(samples.size(), 0));
      std::vector<std::size_t> thermal_candidates;
      for (std::size_t i = 0; i < samples.size() && !rooms.empty(); i += thermal_stride) {
        if (sim::GroupOf(samples[i].surface_class) != sim::ClassGroup::kStructural) continue;
        bool any = false;
        for (std::size_t r = 0; r < rooms.size(); ++r) {
          thermal_masks[r][i] = room_masks[r][i];
          any = any || room_masks[r][i] != 0;
        }
        if (any) thermal_candidates.push_back(i);
      }
      for (const std::string& strategy_name : Split(flags.Get("strategies"))) {
        const std::optional<nbv::Strategy> strategy = nbv::ParseStrategy(strategy_name);
        if (!strategy) {
          std::fprintf(stderr, "unknown strategy %s\n", strategy_name.c_str());
          return 2;
        }
        settings.planner.common.strategy = *strategy;
        settings.planner.common.random_seed = seed;
        settings.scanner_seed = seed;
        RunSummary run;
        run.world = world_name;
        run.strategy = strategy_name;
        run.seed = seed;
        run.room_coverage.resize(rooms.size());
        run.room_scans.assign(rooms.size(), 0);
        run.room_entered.assign(rooms.size(), 0);
        run.room_thermal.assign(rooms.size(), 0.0);
        run.door_passed.assign(doors.size(), 0);
        for (const auto& room : rooms) run.room_names.push_back(room.name);
        for (const auto& door : doors) run.door_names.push_back(door.name);
        std::vector<std::uint8_t> covered(samples.size(), 0), thermal_sensed(samples.size(), 0);
        nbv::testing::RunSimMission(world, caster, settings, [&](nbv::testing::SimStep& step) {
          const std::vector<std::uint8_t> now = eval::CoveredSamples(samples, step.world_points.points);
          for (std::size_t i = 0; i < covered.size(); ++i) covered[i] |= now[i];
          step.world_points = {};
          run.visible = eval::TallyCoverage(samples, covered, visible.visible);
          run.all = eval::TallyCoverage(samples, covered);
          const bool fine = step.insert_resolution_m < 0.2;
          (fine ? run.insert_fine : run.insert_coarse).Add(step.insert_time_s);
          (step.plan.plan.resolution_m < 0.2 ? run.plan_fine : run.plan_coarse).Add(step.plan_time_s);
          run.scans = step.scan;
          if (step.phase == nbv::Phase::kStructural) run.structural_scans = step.scan;
          run.path_m += step.leg_length_m;
          run.plan_total_s += step.plan_time_s;
          if (run.target_scan == 0 && run.visible.by_group[kStructural].share() >= 0.95 &&
              run.visible.by_group[kMep].share() >= 0.90)
            run.target_scan = step.scan;
          // Where the footprint would touch the ground truth on this leg, so a collision can be traced to its cause.
          int leg_collisions = 0;
          Eigen::Vector2d first_collision = Eigen::Vector2d::Zero();
          for (const auto& sample : nbv::testing::SamplePath(step.plan.plan.path, 0.02)) {
            if (step.plan.plan.stop || sim::FootprintFree(world, sample.xy.x(), sample.xy.y(), sample.yaw_rad))
              continue;
            if (leg_collisions++ == 0) first_collision = sample.xy;
          }
          run.collisions += leg_collisions;
          run.stop_reason = step.plan.plan.stop_reason;
          if (!rooms.empty()) {
            bool all_rooms = true;
            for (std::size_t r = 0; r < rooms.size(); ++r) {
              run.room_coverage[r] = eval::TallyCoverage(samples, covered, room_masks[r]);
              all_rooms = all_rooms && run.room_coverage[r].by_group[kStructural].share() >= 0.90;
            }
            if (run.rooms_target_scan == 0 && all_rooms) run.rooms_target_scan = step.scan;
            // What the thermal camera's shots of this scan saw, from the true scanner pose.
            const Eigen::Isometry3d base = Eigen::Translation3d(step.pose.x, step.pose.y, 0.0) *
                                           Eigen::AngleAxisd(step.pose.yaw_rad, Eigen::Vector3d::UnitZ());
            const nbv::NbvSettings& planner = settings.planner.common;
            nbv::bench::MarkThermallySensed(caster, drivers::ScannerPoseOnBase(base, settings.scan.scanner_height_m),
                                            sim::SimThermalCameraSettings{}, static_cast<int>(planner.thermal_shots),
                                            planner.thermal_tilt_deg, samples, thermal_candidates, thermal_sensed);
            bool all_thermal = true;
            for (std::size_t r = 0; r < rooms.size(); ++r) {
              run.room_thermal[r] =
                  eval::TallyCoverage(samples, thermal_sensed, thermal_masks[r]).by_group[kStructural].share();
              all_thermal = all_thermal && run.room_thermal[r] >= 0.90;
            }
            if (run.rooms_thermal_scan == 0 && all_thermal) run.rooms_thermal_scan = step.scan;
            if (!step.plan.plan.stop)
              for (const auto& sample : nbv::testing::SamplePath(step.plan.plan.path, 0.05))
                for (std::size_t d = 0; d < doors.size(); ++d)
                  if (doors[d].Contains(sample.xy.x(), sample.xy.y())) run.door_passed[d] = 1;
            const int scan_room = RoomOf(rooms, step.pose.x, step.pose.y);
            if (scan_room >= 0) {
              ++run.room_scans[scan_room];
              run.room_entered[scan_room] = 1;
            }
            if (!step.plan.plan.stop)
              for (const auto& sample : nbv::testing::SamplePath(step.plan.plan.path, 0.1))
                if (const int room = RoomOf(rooms, sample.xy.x(), sample.xy.y()); room >= 0) run.room_entered[room] = 1;
          }
          csv << fmt::format(
              "{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.2f},{:.3f},{:.3f},{},{}\n", world_name,
              strategy_name, seed, step.scan, step.phase == nbv::Phase::kMep ? "mep" : "structural",
              run.visible.by_group[kStructural].share(), run.visible.by_group[kMep].share(),
              run.visible.by_group[kFurniture].share(), run.visible.overall.share(),
              run.all.by_group[kStructural].share(), run.all.by_group[kMep].share(), run.path_m, step.plan_time_s,
              step.insert_time_s, step.plan.plan.resolution_m, step.plan.mission_complete ? 1 : 0);
          std::printf(
              "  %s %s seed %lu scan %2d %-10s struct %5.1f%% mep %5.1f%% furn %5.1f%%  plan %.2f s (%.1f m) "
              "best %.1f / %.1f  next (%.2f, %.2f)%s\n",
              world_name.c_str(), strategy_name.c_str(), static_cast<unsigned long>(seed), step.scan,
              step.phase == nbv::Phase::kMep ? "mep" : "structural", 100 * run.visible.by_group[kStructural].share(),
              100 * run.visible.by_group[kMep].share(), 100 * run.visible.by_group[kFurniture].share(),
              step.plan_time_s, step.plan.plan.resolution_m, step.plan.plan.best_value, step.plan.plan.stop_threshold,
              step.plan.plan.next_pose.x, step.plan.plan.next_pose.y, step.plan.phase_advanced ? "  -> MEP" : "");
          const nbv::NbvPlan& plan = step.plan.plan;
          if (flags.GetInt("detail") > 0) {
            const nbv::PlanTimings& t = plan.timings;
            std::printf(
                "    times: snapshot %.2f grid %.2f surface field %.2f (captured %.2f stale %.2f) coarse %.2f refine "
                "%.2f s; "
                "%zu candidates, "
                "%zu reachable cells; %s\n",
                t.snapshot_s, t.grid_s, t.surface_field_s, t.captured_s, t.stale_s, t.coarse_s, t.refine_s,
                plan.candidates_evaluated, plan.reachable_cells, plan.stop_reason.c_str());
            if (!plan.room_structural_m2.empty()) {
              std::printf("    rooms: %zu, doors: %zu, robot in %d, planned in %d; sensed / structural m2:",
                          plan.room_structural_m2.size(), plan.doors.size(), plan.robot_room, plan.target_room);
              for (std::size_t r = 0; r < plan.room_structural_m2.size(); ++r)
                std::printf(" %zu: %.0f/%.0f", r, plan.room_sensed_m2[r], plan.room_structural_m2[r]);
              std::printf("\n");
            }
            for (std::size_t i = 0; i < std::min<std::size_t>(plan.top_candidates.size(), flags.GetInt("detail")); ++i)
              std::printf("    top %zu: %s\n", i + 1, CandidateText(plan.top_candidates[i]).c_str());
          }
          if (!flags.Get("probe").empty()) {
            std::vector<double> rect;
            for (const std::string& value : Split(flags.Get("probe"))) rect.push_back(std::stod(value));
            nbv::NbvSettings probed = nbv::SettingsFor(settings.planner, step.plan.phase);
            probed.scanner_height_m = settings.scan.scanner_height_m;
            probed.min_range_m = settings.scan.min_range_m;
            probed.max_range_m = settings.scan.max_range_m;
            if (rect.size() == 4) PrintProbe(*step.map, plan, probed, step.pose, rect);
          }
          if (leg_collisions > 0)
            std::printf("    collision: %d path samples, first at (%.2f, %.2f)\n", leg_collisions, first_collision.x(),
                        first_collision.y());
          std::fflush(stdout);
        });
        runs.push_back(run);
      }
    }
  }

  std::printf(
      "\n| world | strategy | seed | scans (struct+MEP) | structural | MEP | furniture | all-surface struct | "
      "scans to 95/90 | path m | plan s 0.4 m (mean/max) | plan s 0.1 m | insert s 0.4 m | insert s 0.1 m | "
      "collisions |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const RunSummary& run : runs) {
    std::printf(
        "| %s | %s | %lu | %d (%d+%d) | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %s | %.1f | %s | %s | %s | %s | %d |\n",
        run.world.c_str(), run.strategy.c_str(), static_cast<unsigned long>(run.seed), run.scans, run.structural_scans,
        run.scans - run.structural_scans, 100 * run.visible.by_group[kStructural].share(),
        100 * run.visible.by_group[kMep].share(), 100 * run.visible.by_group[kFurniture].share(),
        100 * run.all.by_group[kStructural].share(),
        run.target_scan > 0 ? std::to_string(run.target_scan).c_str() : "never", run.path_m,
        run.plan_coarse.Text().c_str(), run.plan_fine.Text().c_str(), run.insert_coarse.Text().c_str(),
        run.insert_fine.Text().c_str(), run.collisions);
  }
  std::printf("\nvisible-surface coverage per class at the end (%%):\n| world | strategy | seed |");
  for (int c = 0; c < sim::kSurfaceClassCount; ++c)
    std::printf(" %s |", std::string(sim::SurfaceClassName(static_cast<sim::SurfaceClass>(c))).c_str());
  std::printf("\n");
  for (const RunSummary& run : runs) {
    std::printf("| %s | %s | %lu |", run.world.c_str(), run.strategy.c_str(), static_cast<unsigned long>(run.seed));
    for (int c = 0; c < sim::kSurfaceClassCount; ++c) {
      const eval::AreaShare& share = run.visible.by_class[c];
      if (share.total_m2 > 0.0) {
        std::printf(" %.1f (%.0f m2) |", 100 * share.share(), share.total_m2);
      } else {
        std::printf(" - |");
      }
    }
    std::printf(" stop: %s\n", run.stop_reason.c_str());
  }
  for (const RunSummary& run : runs) {
    if (run.room_coverage.empty()) continue;
    std::printf(
        "\nper room, %s %s seed %lu (visible surface; every room >= 90 %% structural at scan %s):\n"
        "| room | structural | MEP | furniture | thermal structural | scans inside | entered |\n"
        "|---|---|---|---|---|---|---|\n",
        run.world.c_str(), run.strategy.c_str(), static_cast<unsigned long>(run.seed),
        run.rooms_target_scan > 0 ? std::to_string(run.rooms_target_scan).c_str() : "never");
    for (std::size_t r = 0; r < run.room_coverage.size(); ++r) {
      const eval::CoverageResult& room = run.room_coverage[r];
      // A room without ducts or pipes (some generated ones) has no MEP share, not 0 %.
      auto share = [&](int group) {
        const eval::AreaShare& a = room.by_group[group];
        return a.total_m2 > 0.0 ? fmt::format("{:.1f} %", 100 * a.share()) : std::string("-");
      };
      std::printf("| %s | %.1f %% (%.0f m2) | %s | %s | %.1f %% | %d | %s |\n", run.room_names[r].c_str(),
                  100 * room.by_group[kStructural].share(), room.by_group[kStructural].total_m2, share(kMep).c_str(),
                  share(kFurniture).c_str(), 100 * run.room_thermal[r], run.room_scans[r],
                  run.room_entered[r] ? "yes" : "no");
    }
    for (std::size_t d = 0; d < run.door_passed.size(); ++d)
      std::printf("  door %s: %s\n", run.door_names[d].c_str(), run.door_passed[d] ? "passed" : "NOT passed");
  }
  // The thermal survey beside MoPATD's (58.5: 14 positions for the 858 m² basement; NBTS took 15.3 % of the 1.29 h
  // scanning session). The thermal camera: the simulated FLIR A65's fields of view, the planner's shots and tilt.
  bool any_rooms = false;
  for (const RunSummary& run : runs) any_rooms = any_rooms || !run.room_thermal.empty();
  if (any_rooms) {
    const nbv::NbvSettings& planner = settings.planner.common;
    std::printf(
        "\nthermal survey (%u shots of %.0f x %.0f deg, tilt %.0f deg; a room is covered at >= 90 %% of its visible "
        "structural surface sensed):\n| planner | world | seed | scans | path m | planning s (total) | rooms >= 90 %% "
        "thermal | least room thermal | scans to every room >= 90 %% | doors passed |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n",
        planner.thermal_shots, planner.thermal_horizontal_fov_deg, planner.thermal_vertical_fov_deg,
        planner.thermal_tilt_deg);
    for (const RunSummary& run : runs) {
      if (run.room_thermal.empty()) continue;
      int covered_rooms = 0, passed = 0;
      for (double share : run.room_thermal) covered_rooms += share >= 0.90 ? 1 : 0;
      for (std::uint8_t door : run.door_passed) passed += door;
      std::printf("| %s | %s | %lu | %d | %.1f | %.0f | %d of %zu | %.1f %% | %s | %d of %zu |\n", run.strategy.c_str(),
                  run.world.c_str(), static_cast<unsigned long>(run.seed), run.scans, run.path_m, run.plan_total_s,
                  covered_rooms, run.room_thermal.size(),
                  100 * *std::min_element(run.room_thermal.begin(), run.room_thermal.end()),
                  run.rooms_thermal_scan > 0 ? std::to_string(run.rooms_thermal_scan).c_str() : "never", passed,
                  run.door_passed.size());
    }
    std::printf(
        "| MoPATD NBTS (paper, 58.5) | 858 m² basement, 4 rooms | - | 14 | - | 711 (15.3 %% of 1.29 h) | - | - | - "
        "| - |\n");
  }
  std::printf("\nCSV: %s\n", flags.Get("csv").c_str());
  return 0;
}
