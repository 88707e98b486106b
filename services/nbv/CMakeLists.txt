# Next-best-view planning (BIMBot Algorithm 2): lib/ holds the algorithm steps, server/ the gRPC binding.
# Algorithm 2's steps one file each, then the strategies (lib/src/strategies, registered in registry.cpp).
add_library(vantage_nbv STATIC
  lib/src/nbv_settings.cpp
  lib/src/occupancy_map.cpp
  lib/src/occupancy_map_io.cpp
  lib/src/down_projection.cpp
  lib/src/connectivity.cpp
  lib/src/candidates.cpp
  lib/src/gain.cpp
  lib/src/surface_gain.cpp
  lib/src/structural_surface.cpp
  lib/src/thermal_view.cpp
  lib/src/rooms.cpp
  lib/src/candidate_scoring.cpp
  lib/src/stopping.cpp
  lib/src/path.cpp
  lib/src/phases.cpp
  lib/src/plan_next_view.cpp
  lib/src/strategies/registry.cpp
  lib/src/strategies/vantage_strategy.cpp
  lib/src/strategies/bimbot_strategy.cpp
  lib/src/strategies/random_strategy.cpp
  lib/src/strategies/nbts_strategy.cpp)
target_include_directories(vantage_nbv PUBLIC lib/include ${OCTOMAP_INCLUDE_DIRS} PRIVATE lib/src)
target_link_libraries(vantage_nbv PUBLIC vantage_geometry ${OCTOMAP_LIBRARIES} TBB::tbb Eigen3::Eigen PRIVATE zstd::libzstd_shared)
vantage_warnings(vantage_nbv)

add_executable(vantage-nbv server/main.cpp)
target_link_libraries(vantage-nbv PRIVATE vantage_nbv vantage_rpc)
vantage_warnings(vantage-nbv)

vantage_unit_test(nbv_gain_test vantage_nbv vantage_test_support)
vantage_unit_test(nbv_path_test vantage_nbv)
vantage_unit_test(nbv_plan_test vantage_nbv vantage_test_support)
vantage_unit_test(nbv_down_projection_test vantage_nbv)
vantage_unit_test(nbv_map_snapshot_test vantage_nbv vantage_test_support)
vantage_unit_test(nbv_settings_test vantage_nbv)
# The strategies alone, without a planning run.
vantage_unit_test(nbv_strategy_test vantage_nbv vantage_test_support)
# NBTS's parts on small analytic maps: the structural surface, the thermal camera's view, rooms and doors.
vantage_unit_test(nbv_nbts_test vantage_nbv)

# The service binding, driven over loopback.
vantage_unit_test(nbv_server_test vantage_rpc vantage_test_support
                  DEFINITIONS VANTAGE_NBV_BINARY="$<TARGET_FILE:vantage-nbv>" RUNS vantage-nbv)

# Short simulated missions against the ground-truth world (reachability and collision-free paths).
vantage_unit_test(nbv_sim_mission_test vantage_nbv vantage_sim vantage_test_support)
