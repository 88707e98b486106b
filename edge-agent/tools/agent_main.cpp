// vantage-agent: the edge agent, talking to the mission service's RobotGateway, on one of two drivers: `sim`, a
// ray-cast TLS on a differential-drive base in a built-in or mesh-file world; `replay`, real scans from a folder with
// a pose prior each, the base moving from one recorded position to the next.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

#include "agent/agent.hpp"
#include "drivers/scan_presets.hpp"
#include "replay/replay_drivers.hpp"
#include "replay/scan_file.hpp"
#include "sim/base/sim_base.hpp"
#include "sim/sensors/pose_keeping_scanner.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/sim_imu.hpp"
#include "sim/sensors/sim_scanner.hpp"
#include "sim/sensors/sim_thermal_camera.hpp"
#include "sim/worlds/calibration_target.hpp"
#include "sim/worlds/world.hpp"
#include "vantage/auth/secret.hpp"
#include "vantage/geometry/logging.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/rpc/grpc_server.hpp"

namespace {

// The simulator's planar state is kept in the agent's state file, so a restarted agent finds the robot where it is.
void SaveBaseState(vantage::agent::StateFile& state, const vantage::sim::SimBase::State& base) {
  auto put = [&](const std::string& key, double value) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", value);
    state.Set(key, text);
  };
  put("sim.odom.x", base.odometry.x);
  put("sim.odom.y", base.odometry.y);
  put("sim.odom.yaw", base.odometry.yaw_rad);
  put("sim.true.x", base.truth.x);
  put("sim.true.y", base.truth.y);
  put("sim.true.yaw", base.truth.yaw_rad);
}

vantage::sim::SimBase::State LoadBaseState(const vantage::agent::StateFile& state) {
  auto get = [&](const std::string& key) { return std::stod(state.Get(key, "0")); };
  return {{get("sim.odom.x"), get("sim.odom.y"), get("sim.odom.yaw")},
          {get("sim.true.x"), get("sim.true.y"), get("sim.true.yaw")}};
}

// A command line the agent cannot run with: the message goes to stderr and the exit code is 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

vantage::agent::AgentSettings SettingsFrom(const vantage::Flags& flags, const vantage::agent::Spool& spool) {
  vantage::agent::AgentSettings settings;
  settings.robot_name = flags.Get("robot-name");
  settings.token = vantage::auth::SecretFromFileOrEnvironment(flags.Get("token-file"), "VANTAGE_ROBOT_TOKEN");
  settings.max_idle_s = flags.GetDouble("max-idle-s");
  const long missions = flags.GetInt("missions");
  if (missions < 0 || missions > 1'000'000) {
    throw UsageError("--missions is " + std::to_string(missions) + "; it must be 0..1000000 (0: no limit)");
  }
  settings.max_missions = static_cast<int>(missions);
  settings.heartbeat_period_s = flags.GetDouble("heartbeat-s");
  settings.realtime = flags.GetBool("realtime");
  if (!flags.Get("preset").empty()) {
    try {
      settings.preset = vantage::drivers::ParsePreset(flags.Get("preset"));
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
  }
  settings.thermal.enabled = flags.GetBool("thermal");
  settings.thermal.shots = static_cast<int>(flags.GetInt("thermal-shots"));
  settings.thermal.tilt_deg = flags.GetDouble("thermal-tilt-deg");
  settings.thermal.seconds_per_shot_s = flags.GetDouble("thermal-seconds-per-shot");
  settings.sim_camera.horizontal_fov_deg = flags.GetDouble("thermal-hfov-deg");
  settings.sim_camera.vertical_fov_deg = flags.GetDouble("thermal-vfov-deg");
  settings.sim_camera.width_px = static_cast<int>(flags.GetInt("thermal-width-px"));
  settings.sim_camera.height_px = static_cast<int>(flags.GetInt("thermal-height-px"));
  settings.sim_camera.noise_sigma_k = flags.GetDouble("thermal-noise-k");
  settings.sim_camera.vignetting_corner_loss_k = flags.GetDouble("thermal-vignetting-k");
  settings.step_times_path = flags.Get("step-times").empty() ? spool.directory() / "step_times.csv"
                                                             : std::filesystem::path(flags.Get("step-times"));
  return settings;
}

// The settings as the flags gave them, refused with the field's range before anything runs.
void CheckSettings(const vantage::agent::AgentSettings& settings) {
  if (const std::optional<std::string> error = settings.Validate()) throw UsageError(*error);
}

void PrintScanSettings(const vantage::agent::AgentSettings& settings) {
  if (settings.preset) {
    std::printf("scanner preset %s: %.6f deg steps, %.0f s per scan\n", vantage::drivers::PresetName(*settings.preset),
                vantage::drivers::PresetStepDeg(*settings.preset),
                vantage::drivers::ScanDurationS(vantage::drivers::WithPreset({}, *settings.preset)));
  } else {
    std::printf("scanner steps as each task asks\n");
  }
}

int RunSim(const vantage::Flags& flags, vantage::agent::Spool& spool, vantage::agent::StateFile& state) {
  const auto seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
  vantage::sim::World world;
  try {
    world = vantage::sim::MakeWorld(flags.Get("world"), seed);
  } catch (const std::exception& error) {
    throw UsageError(std::string("cannot use the world: ") + error.what());
  }
  vantage::drivers::Waypoint start = world.default_start;
  if (!flags.Get("start-x").empty()) start.x = flags.GetDouble("start-x");
  if (!flags.Get("start-y").empty()) start.y = flags.GetDouble("start-y");
  if (!flags.Get("start-yaw").empty()) start.yaw_rad = flags.GetDouble("start-yaw");
  if (!vantage::sim::FootprintFree(world, start.x, start.y, start.yaw_rad)) {
    throw UsageError("the start pose (" + std::to_string(start.x) + ", " + std::to_string(start.y) + ", " +
                     std::to_string(start.yaw_rad) + ") collides with the world '" + world.name + "'");
  }

  const std::string world_key = world.name + "/" + std::to_string(seed);
  vantage::sim::SimBase base(world, start, seed);
  if (state.Get("sim.world") == world_key && state.Has("sim.true.x")) {
    base.SetState(LoadBaseState(state));
    std::printf("resuming at the saved simulator pose (%.2f, %.2f)\n", base.GetState().truth.x,
                base.GetState().truth.y);
  } else {
    state.Set("sim.world", world_key);
    SaveBaseState(state, base.GetState());
    state.Save();
  }

  const vantage::agent::AgentSettings settings = SettingsFrom(flags, spool);
  CheckSettings(settings);
  if (flags.GetBool("calibration-targets")) {
    // MoPATD's calibration set-up: cold reflective targets at several depths in the view of the sweep's first shot
    // (pan 0 at the sweep's tilt) from the start pose, placed before the ray caster is built so the scanner and the
    // camera both see them. At the layout's old default tilt of -15° half of lab's targets were below the view of
    // the shots taken at tilt 0, and those in view were 14 m away, too far for the scan to resolve.
    const vantage::sim::TargetLayout layout =
        vantage::sim::CalibrationSetUp(start.yaw_rad * 180.0 / 3.14159265358979323846, settings.thermal.tilt_deg,
                                       settings.sim_camera.horizontal_fov_deg, settings.sim_camera.vertical_fov_deg);
    const Eigen::Vector3d eye(start.x, start.y, settings.default_scan.scanner_height_m);
    const auto targets = vantage::sim::PlaceTargetsInView(world, eye, layout);
    std::printf("%zu calibration targets placed in view of the start pose\n", targets.size());
  }
  const vantage::sim::RayCaster caster(world.mesh);
  vantage::sim::SimScanner sim_scanner(
      caster, [&base] { return base.TruePose(); }, seed ^ 0x5ca11e5ull);
  vantage::sim::PoseKeepingScanner scanner(sim_scanner);
  vantage::sim::SimThermalCamera camera(
      world, caster, [&scanner] { return scanner.LastPoseWorld(); }, seed ^ 0x7e3a1ull, settings.sim_camera);
  std::printf("world %s seed %llu (%zu triangles), start (%.2f, %.2f, %.2f rad), gateway %s\n", world.name.c_str(),
              static_cast<unsigned long long>(seed), world.mesh.triangles.size(), start.x, start.y, start.yaw_rad,
              flags.Get("gateway").c_str());
  PrintScanSettings(settings);
  std::fflush(stdout);
  vantage::sim::SimImu imu(base, seed ^ 0x1a0ull);
  vantage::agent::Agent agent(
      settings, vantage::MakeChannel(flags.Get("gateway")), base, scanner, spool, state,
      [&] {
        SaveBaseState(state, base.GetState());
        state.Save();
      },
      &imu, &camera);
  return agent.Run();
}

// The replay scanner that also records in the state file which recording comes next, so a restarted agent carries on
// after the last scan it took instead of sending the first recordings again.
class ResumableReplayScanner : public vantage::drivers::Scanner {
 public:
  ResumableReplayScanner(vantage::replay::ReplaySession& session, vantage::agent::StateFile& state)
      : session_(session), scanner_(session), state_(state) {}
  vantage::drivers::Scan Capture(const vantage::drivers::ScanSettings& settings) override {
    vantage::drivers::Scan scan = scanner_.Capture(settings);
    state_.Set("replay.next", std::to_string(session_.position() + 1));
    state_.Save();
    return scan;
  }

 private:
  vantage::replay::ReplaySession& session_;
  vantage::replay::ReplayScanner scanner_;
  vantage::agent::StateFile& state_;
};

// Reads every recording once, before a mission depends on it: a file that cannot be read, is cut short or holds no
// finite point is named now, not when the robot reaches it halfway through the mission.
int CheckReplay(const vantage::replay::ReplaySession& session) {
  std::size_t points = 0;
  for (const vantage::replay::ReplayEntry& entry : session.entries()) {
    vantage::PointCloud scan;
    try {
      scan = vantage::replay::ReadScanFile(entry.path);
    } catch (const std::exception& error) {
      const std::string what = error.what();
      throw UsageError("cannot replay " + entry.path + ": " + what);
    }
    std::size_t finite = 0;
    for (const Eigen::Vector3d& p : scan.points) finite += p.allFinite() ? 1 : 0;
    if (finite == 0) throw UsageError("cannot replay " + entry.path + ": the scan has no finite point");
    points += finite;
  }
  std::printf("replay check: %zu scans, %zu finite points, every file readable\n", session.entries().size(), points);
  return 0;
}

int RunReplay(const vantage::Flags& flags, vantage::agent::Spool& spool, vantage::agent::StateFile& state) {
  vantage::replay::ReplaySettings replay;
  replay.folder = flags.Get("replay-dir");
  replay.poses_csv = flags.Get("replay-poses");
  // Without a mast height the priors round-trip at the default one and the scans say "unknown": the registration
  // service finds the floor in the first scan itself.
  const bool height_given = !flags.Get("replay-scanner-height-m").empty();
  if (height_given) replay.scanner_height_m = flags.GetDouble("replay-scanner-height-m");
  if (replay.folder.empty()) throw UsageError("--driver replay needs --replay-dir");
  std::unique_ptr<vantage::replay::ReplaySession> session;
  try {
    session = std::make_unique<vantage::replay::ReplaySession>(replay);
  } catch (const std::runtime_error& error) {
    throw UsageError(std::string("cannot replay: ") + error.what());
  }
  if (flags.GetBool("replay-check")) return CheckReplay(*session);
  const std::string replay_key = replay.folder + "|" + replay.poses_csv;
  if (state.Get("replay.source") != replay_key) {
    state.Set("replay.source", replay_key);
    state.Set("replay.next", "0");
    state.Save();
  }
  // The session can only step through its recordings, reading each; archives replayed here are small enough.
  const std::size_t resume_at = std::stoul(state.Get("replay.next", "0"));
  for (std::size_t i = 0; i < resume_at && !session->finished(); ++i) {
    session->CaptureHere();
    session->DriveToNext();
  }
  ResumableReplayScanner scanner(*session, state);
  vantage::replay::ReplayBase base(*session);

  vantage::agent::AgentSettings settings = SettingsFrom(flags, spool);
  settings.scanner_height_m = replay.scanner_height_m;
  settings.scanner_height_known = height_given;
  CheckSettings(settings);
  char mast[64] = "mast height found from the data";
  if (height_given) std::snprintf(mast, sizeof mast, "mast %.2f m", replay.scanner_height_m);
  std::printf("replay of %zu scans from %s (%s), starting at scan %zu, gateway %s\n", session->entries().size(),
              replay.folder.c_str(), mast, session->position() + 1, flags.Get("gateway").c_str());
  if (settings.preset) std::printf("the preset does not apply to recorded scans; ignored\n");
  settings.preset.reset();
  std::fflush(stdout);
  vantage::agent::Agent agent(settings, vantage::MakeChannel(flags.Get("gateway")), base, scanner, spool, state);
  return agent.Run();
}

}  // namespace

int main(int argc, char** argv) {
  const vantage::Flags flags(
      argc, argv, "vantage-agent: a robot (simulated or replaying real scans) running the scan-upload-move loop",
      {{"gateway", "127.0.0.1:50060", "address of the vantage.v1.RobotGateway service", "VANTAGE_GATEWAY"},
       {"driver", "sim", "sim: simulated TLS and base in --world; replay: recorded scans from --replay-dir", ""},
       {"world", "two_rooms",
        "sim: a built-in world (two_rooms, lab, basement, narrow, hall), gen:SEED (a generated building) or a mesh "
        "file (.obj, .ply, .stl, .ifc, "
        ".gltf...)",
        "VANTAGE_WORLD"},
       {"seed", "1", "sim: seed of the world and of the simulated sensors", "VANTAGE_SEED"},
       {"preset", "", "sim: scanner resolution preset 1/32, 1/16, 1/8 or 1/4; empty: the steps each task asks for", ""},
       {"start-x", "", "sim: true start x in the world (m); empty: the world's free start spot", ""},
       {"start-y", "", "sim: true start y in the world (m)", ""},
       {"start-yaw", "", "sim: true start heading (rad)", ""},
       {"replay-dir", "", "replay: folder of scans (.ply, .pcd, .xyz ...) with a .pose file each or a poses.csv", ""},
       {"replay-poses", "", "replay: a CSV of pose priors that also orders the scans; empty: see --replay-dir", ""},
       {"replay-scanner-height-m", "",
        "replay: the scanner's height above the floor, an override; empty: the floor is found in the first scan", ""},
       {"replay-check", "false", "replay: read every scan once, name any bad file (exit 2) and exit; no gateway", ""},
       {"thermal", "false", "take MoPATD's 360 deg thermal sweep after each scan (a simulated shot renders ~1 s)", ""},
       {"thermal-shots", "10", "thermal shots per sweep (m), at pans 0, 360/m, ...", ""},
       {"thermal-tilt-deg", "0", "tilt of the thermal camera for the sweep, up positive (deg)", ""},
       {"thermal-seconds-per-shot", "1", "the robot's time per shot: the head turns and the camera settles (s)", ""},
       {"thermal-hfov-deg", "45", "sim: thermal camera horizontal field of view (deg)", ""},
       {"thermal-vfov-deg", "37", "sim: thermal camera vertical field of view (deg)", ""},
       {"thermal-width-px", "640", "sim: thermal image width (px)", ""},
       {"thermal-height-px", "512", "sim: thermal image height (px)", ""},
       {"thermal-noise-k", "0.4", "sim: thermal noise sigma (K)", ""},
       {"thermal-vignetting-k", "1.5", "sim: vignetting loss at the image corners (K)", ""},
       {"calibration-targets", "false", "sim: place MoPATD's calibration targets in view of the start pose", ""},
       {"realtime", "false", "sleep the simulated drive and scan durations instead of only reporting them", ""},
       {"step-times", "", "CSV of simulated drive and scan durations, a row per scan; empty: in --spool-dir", ""},
       {"spool-dir", "agent-spool", "directory for spooled scans and the agent's state", "VANTAGE_SPOOL_DIR"},
       {"robot-name", "sim-1", "name to register the robot under", ""},
       {"token-file", "", "file holding the robot's bearer token (else env VANTAGE_ROBOT_TOKEN)",
        "VANTAGE_ROBOT_TOKEN_FILE"},
       {"max-idle-s", "600", "exit (code 3) after this long without a task or an acknowledged upload", ""},
       {"missions", "0", "exit (code 0) after this many missions are done; 0: serve one mission after another", ""},
       {"heartbeat-s", "3", "heartbeat period", ""},
       {"log-level", "info", "spdlog level", ""}});
  vantage::SetupLogging("vantage-agent", flags.Get("log-level"));

  try {
    vantage::agent::Spool spool(flags.Get("spool-dir"));
    vantage::agent::StateFile state(spool.directory() / "state.txt");
    const std::string& driver = flags.Get("driver");
    if (driver == "sim") return RunSim(flags, spool, state);
    if (driver == "replay") return RunReplay(flags, spool, state);
    throw UsageError("unknown driver '" + driver + "' (known: sim, replay)");
  } catch (const UsageError& error) {
    std::cerr << "vantage-agent: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    spdlog::error("vantage-agent: {}", error.what());
    return 1;
  }
}
