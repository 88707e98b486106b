# The mission service, in layers: lib/ (the mission's pure logic: state machine, step decision, poses and routes),
# store/ (PostgreSQL, the only SQL in the project), grpc/ (the robot gateway and fleet APIs, the orchestrator that
# calls registration and planning), http/ (REST, Server-Sent Events, the dashboard's files) and main.cpp.
find_package(nlohmann_json 3 REQUIRED)
find_package(absl CONFIG REQUIRED)

add_library(vantage_mission_lib STATIC
  lib/state_machine.cpp
  lib/mission_step.cpp
  lib/mission_settings.cpp
  lib/task_pose.cpp
  lib/rescan_route.cpp
  lib/unreached_goals.cpp
  lib/combined_cloud.cpp
  lib/change_notifier.cpp)
target_include_directories(vantage_mission_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(vantage_mission_lib PUBLIC vantage_proto vantage_wire Threads::Threads)
vantage_warnings(vantage_mission_lib)

add_library(vantage_mission_store STATIC
  store/connection_pool.cpp
  store/migrations.cpp
  store/store_sql.cpp
  store/robots.cpp
  store/missions.cpp
  store/scans.cpp
  store/thermal_shots.cpp
  store/registrations.cpp
  store/plans.cpp
  store/planes.cpp
  store/calibrations.cpp
  store/events.cpp)
target_link_libraries(vantage_mission_store PUBLIC vantage_mission_lib nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::PQXX)
vantage_warnings(vantage_mission_store)

add_library(vantage_mission_grpc STATIC
  grpc/robot_gateway.cpp
  grpc/fleet_service.cpp
  grpc/orchestrator.cpp
  grpc/service_maps.cpp
  grpc/thermal_model_sync.cpp
  grpc/calibration_step.cpp)
target_link_libraries(vantage_mission_grpc PUBLIC vantage_mission_store vantage_wire vantage_rpc spdlog::spdlog
                                                  Threads::Threads)
vantage_warnings(vantage_mission_grpc)

# The REST + Server-Sent Events gateway and the dashboard's files over Boost.Beast (only http_server.cpp includes
# Beast, which is header-heavy).
find_package(Boost 1.74 REQUIRED)
add_library(vantage_mission_http STATIC
  http/json_error.cpp
  http/request_target.cpp
  http/router.cpp
  http/map_view.cpp
  http/event_stream.cpp
  http/rest_api.cpp
  http/static_files.cpp
  http/http_gateway.cpp
  http/http_server.cpp
  http/http_stack.cpp)
target_link_libraries(vantage_mission_http PUBLIC vantage_mission_grpc vantage_auth Boost::headers absl::status)
vantage_warnings(vantage_mission_http)

add_executable(vantage-mission main.cpp)
target_link_libraries(vantage-mission PRIVATE vantage_mission_grpc vantage_mission_http PkgConfig::PQXX)
vantage_warnings(vantage-mission)

# Pure: no database, no process.
vantage_unit_test(mission_state_machine_test vantage_mission_lib)
vantage_unit_test(mission_step_test vantage_mission_lib)
vantage_unit_test(mission_task_pose_test vantage_mission_lib)
vantage_unit_test(mission_rescan_route_test vantage_mission_lib)
vantage_unit_test(mission_unreached_goals_test vantage_mission_lib)
vantage_unit_test(mission_settings_test vantage_mission_lib)
# The REST gateway's routing, auth, errors and formats alone.
vantage_unit_test(mission_http_router_test vantage_mission_http vantage_test_support)
vantage_unit_test(mission_http_json_error_test vantage_mission_http)
vantage_unit_test(mission_http_request_target_test vantage_mission_http)
vantage_unit_test(mission_http_map_view_test vantage_mission_http)
vantage_unit_test(mission_http_gateway_test vantage_mission_http vantage_test_support)
vantage_unit_test(mission_http_static_files_test vantage_mission_http)
vantage_unit_test(mission_http_server_test vantage_mission_http vantage_test_support)

# Over a real PostgreSQL (the test binaries start a throwaway cluster, tests/support/database).
vantage_unit_test(mission_store_test vantage_test_database vantage_wire)
vantage_unit_test(mission_gateway_test vantage_mission_grpc vantage_test_database)
vantage_unit_test(mission_store_thermal_test vantage_mission_grpc vantage_test_database vantage_wire vantage_agent)
vantage_unit_test(mission_rest_test vantage_mission_http vantage_test_database)

# The orchestrator against the real registration, planner and thermal-model binaries, with simulated scans.
vantage_unit_test(mission_orchestrator_test vantage_mission_grpc vantage_test_database vantage_sim vantage_test_support
  DEFINITIONS VANTAGE_REGISTRATION_BINARY="$<TARGET_FILE:vantage-registration>"
              VANTAGE_NBV_BINARY="$<TARGET_FILE:vantage-nbv>"
              VANTAGE_THERMAL_MODEL_BINARY="$<TARGET_FILE:vantage-thermal-model>"
  RUNS vantage-registration vantage-nbv vantage-thermal-model)
# Hostile input against the mission binary over gRPC and REST, the database compared before and after each attack.
vantage_unit_test(mission_attack_table_test vantage_test_database vantage_wire vantage_grpc vantage_test_support
  DEFINITIONS VANTAGE_MISSION_BINARY="$<TARGET_FILE:vantage-mission>"
  RUNS vantage-mission)
