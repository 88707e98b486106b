# Edge agent: drivers (interfaces), the simulated world and drivers, the evaluator and the agent loop.
add_library(vantage_sim STATIC
  sim/surface_class.cpp sim/mesh.cpp sim/floor_grid.cpp sim/world.cpp sim/two_rooms.cpp sim/surface_sampling.cpp
  sim/ray_caster.cpp sim/sim_scanner.cpp sim/sim_base.cpp)
target_include_directories(vantage_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vantage_sim PUBLIC vantage_common Eigen3::Eigen PRIVATE embree TBB::tbb)
vantage_warnings(vantage_sim)

vantage_unit_test(sim_world_test vantage_sim)
vantage_unit_test(sim_ray_caster_test vantage_sim)
vantage_unit_test(sim_scanner_test vantage_sim)
vantage_unit_test(sim_base_test vantage_sim)

add_library(vantage_eval STATIC eval/coverage.cpp eval/errors.cpp eval/ply.cpp eval/report.cpp)
target_include_directories(vantage_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vantage_eval PUBLIC vantage_sim PRIVATE nanoflann::nanoflann TBB::tbb)
vantage_warnings(vantage_eval)

add_executable(vantage-eval tools/eval_main.cpp)
target_link_libraries(vantage-eval PRIVATE vantage_eval vantage_sim vantage_common vantage_proto)
vantage_warnings(vantage-eval)

vantage_unit_test(eval_coverage_test vantage_eval)
vantage_unit_test(eval_errors_test vantage_eval)
vantage_unit_test(eval_ply_test vantage_eval)

add_library(vantage_agent STATIC agent/agent.cpp agent/spool.cpp agent/state_file.cpp agent/uuid.cpp)
target_include_directories(vantage_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vantage_agent PUBLIC vantage_common vantage_proto gRPC::grpc++ spdlog::spdlog)
vantage_warnings(vantage_agent)

add_executable(vantage-agent tools/agent_main.cpp)
target_link_libraries(vantage-agent PRIVATE vantage_agent vantage_sim vantage_common)
vantage_warnings(vantage-agent)

vantage_unit_test(agent_spool_test vantage_agent)
vantage_unit_test(agent_loop_test vantage_agent vantage_sim)

add_executable(vantage-sim-scan tools/sim_scan_main.cpp)
target_link_libraries(vantage-sim-scan PRIVATE vantage_eval vantage_sim vantage_common)
vantage_warnings(vantage-sim-scan)
