# Registration: lib/ holds the algorithms (no RPC, no database); server/ binds them to vantage.v1.Registration.
add_library(vantage_registration STATIC
  lib/src/kdtree.cpp
  lib/src/normals.cpp
  lib/src/preprocess.cpp
  lib/src/normalize_pose.cpp
  lib/src/icp.cpp
  lib/src/quality_gate.cpp
  lib/src/combined_map.cpp
  lib/src/register_scan.cpp
  lib/src/pose_graph.cpp
  lib/src/refine_poses.cpp)
target_include_directories(vantage_registration PUBLIC lib/include)
target_link_libraries(vantage_registration PUBLIC vantage_common Eigen3::Eigen nanoflann::nanoflann TBB::tbb
                                                  spdlog::spdlog)
vantage_warnings(vantage_registration)

add_executable(vantage-registration server/main.cpp)
target_link_libraries(vantage-registration PRIVATE vantage_registration vantage_common vantage_proto)
vantage_warnings(vantage-registration)

vantage_unit_test(registration_test vantage_registration)
vantage_unit_test(registration_pose_graph_test vantage_registration)
# Simulated missions: ray-cast scans of the sim worlds with known poses.
vantage_unit_test(registration_sim_test vantage_registration vantage_sim)
