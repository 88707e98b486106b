# Whole simulated missions per world, strategy and seed: the headline coverage-vs-scans table, and NBV step times.
add_executable(nbv_mission_bench nbv_mission_bench.cpp)
target_link_libraries(nbv_mission_bench PRIVATE vantage_nbv vantage_eval vantage_sim vantage_rpc vantage_test_support)
vantage_warnings(nbv_mission_bench)
