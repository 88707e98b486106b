# The mission service: the PostgreSQL store (the only SQL in the project), the mission state machine, the robot
# gateway and fleet gRPC APIs, and the orchestrator that drives registration and planning.
add_library(vantage_mission_store STATIC
  state_machine.cpp
  store/connection_pool.cpp
  store/migrations.cpp
  store/proto_json.cpp
  store/store.cpp)
target_include_directories(vantage_mission_store PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(vantage_mission_store PUBLIC vantage_proto PkgConfig::PQXX spdlog::spdlog)
vantage_warnings(vantage_mission_store)

add_library(vantage_mission_service STATIC
  mission_settings.cpp
  task_pose.cpp
  rescan_route.cpp
  unreached_goals.cpp
  service_calls.cpp
  change_notifier.cpp
  combined_cloud.cpp
  robot_gateway.cpp
  fleet_service.cpp
  orchestrator.cpp)
target_link_libraries(vantage_mission_service PUBLIC vantage_mission_store vantage_wire vantage_rpc Threads::Threads)
vantage_warnings(vantage_mission_service)

# The REST + Server-Sent Events gateway and the dashboard's files over Boost.Beast (only http_server.cpp includes
# Beast, which is header-heavy).
find_package(Boost 1.74 REQUIRED)
find_package(OpenSSL REQUIRED)
add_library(vantage_mission_http STATIC
  http/json_error.cpp
  http/bearer_auth.cpp
  http/request_target.cpp
  http/router.cpp
  http/map_view.cpp
  http/event_stream.cpp
  http/rest_api.cpp
  http/static_files.cpp
  http/http_gateway.cpp
  http/http_server.cpp
  http/http_stack.cpp)
target_link_libraries(vantage_mission_http PUBLIC vantage_mission_service Boost::headers PRIVATE OpenSSL::Crypto)
vantage_warnings(vantage_mission_http)

add_executable(vantage-mission main.cpp)
target_link_libraries(vantage-mission PRIVATE vantage_mission_service vantage_mission_http)
vantage_warnings(vantage-mission)

# A throwaway PostgreSQL for the tests (scripts/pg-start.sh) unless VANTAGE_TEST_DATABASE_URL names one.
add_library(vantage_mission_testing STATIC testing/test_database.cpp)
target_link_libraries(vantage_mission_testing PUBLIC vantage_mission_store GTest::gtest)
vantage_warnings(vantage_mission_testing)

vantage_unit_test(mission_state_machine_test vantage_mission_store)
vantage_unit_test(mission_store_test vantage_mission_testing vantage_wire)
vantage_unit_test(mission_gateway_test vantage_mission_service vantage_mission_testing)
vantage_unit_test(mission_orchestration_test vantage_mission_service)

# The orchestrator against the real registration and planner binaries, with simulated scans.
vantage_unit_test(mission_orchestrator_test vantage_mission_service vantage_mission_testing vantage_sim vantage_test_support)
target_compile_definitions(mission_orchestrator_test PRIVATE
  VANTAGE_REGISTRATION_BINARY="$<TARGET_FILE:vantage-registration>" VANTAGE_NBV_BINARY="$<TARGET_FILE:vantage-nbv>")
add_dependencies(mission_orchestrator_test vantage-registration vantage-nbv)

# The REST gateway: routing, auth, errors and formats alone; then over a real database and a loopback socket.
vantage_unit_test(mission_http_test vantage_mission_http)
vantage_unit_test(mission_rest_test vantage_mission_http vantage_mission_testing)
