// vantage-agent: the edge agent on a simulated robot — a ray-cast TLS on a differential-drive base in a built-in
// world, talking to the mission service's RobotGateway.
#include <cstdio>
#include <iostream>
#include <string>

#include <spdlog/spdlog.h>

#include "agent/agent.hpp"
#include "sim/ray_caster.hpp"
#include "sim/sim_base.hpp"
#include "sim/sim_scanner.hpp"
#include "sim/world.hpp"
#include "vantage/common/flags.hpp"
#include "vantage/common/grpc_server.hpp"
#include "vantage/common/logging.hpp"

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

}  // namespace

int main(int argc, char** argv) {
  const vantage::Flags flags(
      argc, argv, "vantage-agent: simulated robot (TLS + base) running the scan-upload-move loop",
      {{"gateway", "127.0.0.1:50060", "address of the vantage.v1.RobotGateway service", "VANTAGE_GATEWAY"},
       {"world", "two_rooms", "simulated world", "VANTAGE_WORLD"},
       {"seed", "1", "seed of the world and of the simulated sensors", "VANTAGE_SEED"},
       {"start-x", "", "true start x in the world (m); empty: the world's free start spot", ""},
       {"start-y", "", "true start y in the world (m)", ""},
       {"start-yaw", "", "true start heading (rad)", ""},
       {"spool-dir", "agent-spool", "directory for spooled scans and the agent's state", "VANTAGE_SPOOL_DIR"},
       {"robot-name", "sim-1", "name to register the robot under", ""},
       {"max-idle-s", "600", "exit (code 3) after this long without a task or an acknowledged upload", ""},
       {"heartbeat-s", "3", "heartbeat period", ""},
       {"log-level", "info", "spdlog level", ""}});
  vantage::SetupLogging("vantage-agent", flags.Get("log-level"));

  try {
    const auto seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
    const vantage::sim::World world = vantage::sim::MakeWorld(flags.Get("world"), seed);
    vantage::drivers::Waypoint start = world.default_start;
    if (!flags.Get("start-x").empty()) start.x = flags.GetDouble("start-x");
    if (!flags.Get("start-y").empty()) start.y = flags.GetDouble("start-y");
    if (!flags.Get("start-yaw").empty()) start.yaw_rad = flags.GetDouble("start-yaw");
    if (!vantage::sim::FootprintFree(world, start.x, start.y, start.yaw_rad)) {
      std::cerr << "vantage-agent: the start pose (" << start.x << ", " << start.y << ", " << start.yaw_rad
                << ") collides with the world '" << world.name << "'\n";
      return 2;
    }

    vantage::agent::Spool spool(flags.Get("spool-dir"));
    vantage::agent::StateFile state(spool.directory() / "state.txt");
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

    const vantage::sim::RayCaster caster(world.mesh);
    vantage::sim::SimScanner scanner(
        caster, [&base] { return base.TruePose(); }, seed ^ 0x5ca11e5ull);

    vantage::agent::AgentSettings settings;
    settings.robot_name = flags.Get("robot-name");
    settings.max_idle_s = flags.GetDouble("max-idle-s");
    settings.heartbeat_period_s = flags.GetDouble("heartbeat-s");
    std::printf("world %s seed %llu, start (%.2f, %.2f, %.2f rad), gateway %s\n", world.name.c_str(),
                static_cast<unsigned long long>(seed), start.x, start.y, start.yaw_rad, flags.Get("gateway").c_str());
    std::fflush(stdout);
    vantage::agent::Agent agent(settings, vantage::MakeChannel(flags.Get("gateway")), base, scanner, spool, state, [&] {
      SaveBaseState(state, base.GetState());
      state.Save();
    });
    return agent.Run();
  } catch (const std::exception& error) {
    spdlog::error("vantage-agent: {}", error.what());
    return 1;
  }
}
