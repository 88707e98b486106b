# The robot-side loop: register, scan, upload (spooled), drive, repeat.
add_library(vantage_agent STATIC agent.cpp agent_settings.cpp imu_leg.cpp spool.cpp state_file.cpp thermal_sweep.cpp
                          uuid.cpp)
target_include_directories(vantage_agent PUBLIC ${PROJECT_SOURCE_DIR}/edge-agent)
target_link_libraries(vantage_agent PUBLIC vantage_geometry vantage_rpc vantage_auth spdlog::spdlog)
vantage_warnings(vantage_agent)

add_executable(vantage-agent ${PROJECT_SOURCE_DIR}/edge-agent/tools/agent_main.cpp)
target_link_libraries(vantage-agent PRIVATE vantage_agent vantage_sim vantage_replay vantage_rpc)
vantage_warnings(vantage-agent)

vantage_unit_test(agent_spool_test vantage_agent)
vantage_unit_test(agent_loop_test vantage_agent vantage_sim)
vantage_unit_test(agent_missions_test vantage_agent vantage_sim)
vantage_unit_test(agent_replay_test vantage_agent vantage_replay)
vantage_unit_test(agent_imu_leg_test vantage_agent vantage_sim)
vantage_unit_test(agent_settings_test vantage_agent)
vantage_unit_test(agent_thermal_sweep_test vantage_agent)
