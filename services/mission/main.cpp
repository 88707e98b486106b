// vantage-mission: the robot gateway and fleet gRPC APIs over PostgreSQL, and the orchestrator that drives each
// mission's scan → register → plan → move loop through the registration, planner and thermal-model services; the
// admin API (tokens); with a token configured (at start-up or in the database), also the REST API, the mission event
// stream and the dashboard over HTTP. Every call but health needs a bearer token (DESIGN §7).
#include <spdlog/spdlog.h>

#include "mission/grpc/admin_service.hpp"
#include "mission/grpc/fleet_service.hpp"
#include "mission/grpc/orchestrator.hpp"
#include "mission/grpc/robot_gateway.hpp"
#include "mission/grpc/stored_tokens.hpp"
#include "mission/http/http_stack.hpp"
#include "mission/lib/change_notifier.hpp"
#include "mission/store/connection_pool.hpp"
#include "mission/store/store.hpp"
#include "vantage/auth/secret.hpp"
#include "vantage/geometry/logging.hpp"
#include "vantage/rpc/flags.hpp"
#include "vantage/rpc/grpc_server.hpp"
#include "vantage/rpc/security_flags.hpp"

int main(int argc, char** argv) {
  using namespace vantage;
  std::vector<FlagSpec> specs = {
      {"listen", "127.0.0.1:50060", "address to serve RobotGateway and Fleet on", "VANTAGE_MISSION_LISTEN"},
      {"database-url", "", "PostgreSQL connection URL", "VANTAGE_DATABASE_URL"},
      {"registration", "127.0.0.1:50061", "address of the registration service", "VANTAGE_REGISTRATION"},
      {"planner", "127.0.0.1:50062", "address of the planner (nbv) service", "VANTAGE_PLANNER"},
      {"thermal-model", "127.0.0.1:50063", "address of the thermal-model service (the building's planes)",
       "VANTAGE_THERMAL_MODEL"},
      {"max-points-per-chunk", "1048576", "upload limit: points in one chunk", ""},
      {"max-chunks-per-scan", "4096", "upload limit: chunks in one scan", ""},
      {"max-points-per-scan", std::to_string(kMaxScanPoints),
       "upload limit: points in one scan (at most kMaxScanPoints, what registration and nbv take)", ""},
      {"max-long-poll-s", "10", "longest a NextTask call waits for a task", ""},
      {"registration-deadline-s", "120", "deadline of one RegisterScan call", ""},
      {"planner-deadline-s", "120", "deadline of one PlanNextView call", ""},
      {"thermal-model-deadline-s", "120", "deadline of one call to the thermal-model service (AddScan: a plane update)",
       ""},
      {"mep-phase", "false", "after the structural phase stops, run the MEP phase", "VANTAGE_MEP_PHASE"},
      {"refine-poses", "true", "refine every scan's pose with the registration service's pose graph",
       "VANTAGE_REFINE_POSES"},
      {"http-listen", "127.0.0.1:8060", "address of the REST API and dashboard (port 0: a free one)",
       "VANTAGE_HTTP_LISTEN"},
      {"admin-token-file", "",
       "file holding the bootstrap admin token (to create the first tokens); or the token in env "
       "VANTAGE_ADMIN_TOKEN",
       "VANTAGE_ADMIN_TOKEN_FILE"},
      {"operator-token-file", "", "file holding an operator token; or the token in env VANTAGE_OPERATOR_TOKEN",
       "VANTAGE_OPERATOR_TOKEN_FILE"},
      {"operator-token-sha256", "", "an operator token's SHA-256 (hex) instead of the token itself",
       "VANTAGE_OPERATOR_TOKEN_SHA256"},
      {"web-dir", "web/dist", "the built dashboard's folder", "VANTAGE_WEB_DIR"},
      {"log-level", "info", "trace, debug, info, warn, error", "VANTAGE_LOG_LEVEL"},
  };
  // The service token it presents to registration, nbv and thermal-model, and TLS to them and on its own port.
  for (FlagSpec& spec : ServiceTokenFlagSpecs(false)) specs.push_back(std::move(spec));
  for (FlagSpec& spec : ClientTransportFlagSpecs()) specs.push_back(std::move(spec));
  for (FlagSpec& spec : ServerTransportFlagSpecs()) specs.push_back(std::move(spec));
  const Flags flags(argc, argv, "vantage-mission: robot gateway, fleet API and mission orchestrator", std::move(specs));
  SetupLogging("mission", flags.Get("log-level"));
  if (flags.Get("database-url").empty()) {
    spdlog::critical("event=config_error reason=\"--database-url (or VANTAGE_DATABASE_URL) is required\"");
    return 2;
  }
  // One channel setting for the three services: every call on their channels carries the token.
  ChannelSettings services_channel;
  services_channel.bearer_token = RequireServiceToken(flags);
  ApplyClientTransportFlags(flags, services_channel);
  const auto channel_to = [&](const std::string& flag) {
    ChannelSettings settings = services_channel;
    settings.address = flags.Get(flag);
    return MakeChannel(settings);
  };
  try {
    mission::ConnectionPool pool({.database_url = flags.Get("database-url")});
    mission::Store store(pool);
    const int applied = store.Migrate();
    spdlog::info("event=database_ready migrations_applied={}", applied);
    mission::ChangeNotifier notifier;

    mission::RobotGatewaySettings gateway_settings;
    gateway_settings.limits.max_points_per_chunk = static_cast<std::uint32_t>(flags.GetInt("max-points-per-chunk"));
    gateway_settings.limits.max_chunks_per_scan = static_cast<std::uint32_t>(flags.GetInt("max-chunks-per-scan"));
    gateway_settings.limits.max_points_per_scan = static_cast<std::uint64_t>(flags.GetInt("max-points-per-scan"));
    if (flags.GetInt("max-points-per-scan") <= 0 || gateway_settings.limits.max_points_per_scan > kMaxScanPoints) {
      spdlog::critical("event=config_error reason=\"--max-points-per-scan must be from 1 to {}\"", kMaxScanPoints);
      return 2;
    }
    gateway_settings.max_long_poll =
        std::chrono::milliseconds(static_cast<long>(flags.GetDouble("max-long-poll-s") * 1000));
    // Who is calling: the start-up tokens, then the database's (tokens made through the admin API). A plain token is
    // hashed here and kept nowhere else (DESIGN §7: tokens are stored hashed); no token is taken from the command
    // line, which `ps` shows.
    auth::StaticTokens startup_tokens;
    const std::string admin_token =
        auth::SecretFromFileOrEnvironment(flags.Get("admin-token-file"), "VANTAGE_ADMIN_TOKEN");
    if (!admin_token.empty()) {
      startup_tokens.Add({.role = auth::Role::kAdmin, .robot_id = "", .token_id = "startup-admin"},
                         auth::DigestOf(admin_token));
    }
    const auth::Principal startup_operator{
        .role = auth::Role::kOperator, .robot_id = "", .token_id = "startup-operator"};
    const std::string operator_token =
        auth::SecretFromFileOrEnvironment(flags.Get("operator-token-file"), "VANTAGE_OPERATOR_TOKEN");
    if (!operator_token.empty()) startup_tokens.Add(startup_operator, auth::DigestOf(operator_token));
    if (!flags.Get("operator-token-sha256").empty()) {
      const auto digest = auth::DigestFromHex(flags.Get("operator-token-sha256"));
      if (!digest) throw std::runtime_error("--operator-token-sha256 must be 64 hex digits");
      startup_tokens.Add(startup_operator, *digest);
    }
    const mission::StoredTokens stored_tokens(store);
    const auth::FirstOf authenticator({&startup_tokens, &stored_tokens});

    mission::RobotGateway gateway(store, notifier, authenticator, gateway_settings);
    mission::FleetOperations fleet_operations(store, notifier);
    mission::FleetService fleet(fleet_operations, authenticator);
    mission::AdminOperations admin_operations(store);
    mission::AdminService admin(admin_operations, authenticator);

    mission::OrchestratorSettings orchestrator_settings;
    orchestrator_settings.registration_deadline =
        std::chrono::milliseconds(static_cast<long>(flags.GetDouble("registration-deadline-s") * 1000));
    orchestrator_settings.planner_deadline =
        std::chrono::milliseconds(static_cast<long>(flags.GetDouble("planner-deadline-s") * 1000));
    orchestrator_settings.thermal_model_deadline =
        std::chrono::milliseconds(static_cast<long>(flags.GetDouble("thermal-model-deadline-s") * 1000));
    orchestrator_settings.mep_phase = flags.GetBool("mep-phase");
    orchestrator_settings.refine_poses = flags.GetBool("refine-poses");
    mission::Orchestrator orchestrator(store, notifier, v1::Registration::NewStub(channel_to("registration")),
                                       v1::Planner::NewStub(channel_to("planner")),
                                       v1::ThermalModel::NewStub(channel_to("thermal-model")), orchestrator_settings);
    orchestrator.Start();

    std::unique_ptr<mission::http::HttpStack> http_stack;
    if (startup_tokens.empty() && !store.HasLiveTokens()) {
      spdlog::info(
          "event=http_disabled reason=\"no token: none at start-up (--admin-token-file, --operator-token-file, "
          "VANTAGE_ADMIN_TOKEN, VANTAGE_OPERATOR_TOKEN) and none in the database\"");
    } else {
      mission::http::HttpStackSettings http_settings;
      http_settings.server.listen_address = flags.Get("http-listen");
      http_settings.web_dir = flags.Get("web-dir");
      http_stack = std::make_unique<mission::http::HttpStack>(http_settings, authenticator, store, notifier,
                                                              fleet_operations, admin_operations);
      const int http_port = http_stack->Start();
      spdlog::info("event=http_listening address={} port={} web_dir={}", http_settings.server.listen_address, http_port,
                   http_settings.web_dir.string());
    }

    GrpcServerSettings server_settings;
    server_settings.listen_address = flags.Get("listen");
    ApplyServerTransportFlags(flags, server_settings);
    RunGrpcServer(server_settings, {&gateway, &fleet, &admin});
    if (http_stack) http_stack->Stop();
    orchestrator.Stop();
  } catch (const std::exception& error) {
    spdlog::critical("event=fatal reason=\"{}\"", error.what());
    return 1;
  }
  return 0;
}
