# Registration: lib/ holds the algorithms (no RPC, no database); server/ binds them to vantage.v1.Registration.

# PCL's NDT, alone in one translation unit: its headers compile slowly and GCC 12 flags PCL's own templates (Eigen SVD,
# SSE loads) as it inlines them here; the code is not ours, so those two warnings are off for this file only.
find_package(PCL 1.13 REQUIRED COMPONENTS common registration filters kdtree search)
add_library(vantage_registration_ndt STATIC lib/src/ndt.cpp)
target_include_directories(vantage_registration_ndt PUBLIC lib/include)
target_include_directories(vantage_registration_ndt SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(vantage_registration_ndt PRIVATE ${PCL_DEFINITIONS})
# The PCL libraries NDT needs, not ${PCL_LIBRARIES}: that list drags VTK into the service binary.
target_link_libraries(vantage_registration_ndt PUBLIC Eigen3::Eigen PRIVATE vantage_geometry spdlog::spdlog pcl_registration
                                                                            pcl_filters pcl_search pcl_kdtree pcl_common)
vantage_warnings(vantage_registration_ndt)
target_compile_options(vantage_registration_ndt PRIVATE -Wno-maybe-uninitialized -Wno-array-bounds)

add_library(vantage_registration STATIC
  lib/src/normals.cpp
  lib/src/preprocess.cpp
  lib/src/normalize_pose.cpp
  lib/src/icp.cpp
  lib/src/quality_gate.cpp
  lib/src/combined_map.cpp
  lib/src/register_scan.cpp
  lib/src/pose_graph.cpp
  lib/src/refine_poses.cpp
  lib/src/memory.cpp)
target_include_directories(vantage_registration PUBLIC lib/include)
# Abseil (installed with gRPC) for its flat hash set: the voxel sets of map cropping and preprocessing.
find_package(absl REQUIRED)
target_link_libraries(vantage_registration PUBLIC vantage_geometry Eigen3::Eigen nanoflann::nanoflann TBB::tbb
                                                  spdlog::spdlog absl::flat_hash_set vantage_registration_ndt)
vantage_warnings(vantage_registration)

add_executable(vantage-registration server/main.cpp)
target_link_libraries(vantage-registration PRIVATE vantage_registration vantage_rpc)
vantage_warnings(vantage-registration)

# One test per module; registration_test_world.hpp holds the ray-cast rooms several of them share.
vantage_unit_test(registration_preprocess_test vantage_registration)
vantage_unit_test(registration_normalize_pose_test vantage_registration)
vantage_unit_test(registration_icp_test vantage_registration)
vantage_unit_test(registration_register_scan_test vantage_registration)
vantage_unit_test(registration_combined_map_test vantage_registration)
vantage_unit_test(registration_quality_gate_test vantage_registration)
vantage_unit_test(registration_kitti_test vantage_registration vantage_replay vantage_wire)
vantage_unit_test(registration_pose_graph_test vantage_registration)
# Simulated missions: ray-cast scans of the sim worlds with known poses.
vantage_unit_test(registration_sim_test vantage_registration vantage_sim vantage_test_support)
vantage_unit_test(registration_imu_test vantage_registration vantage_sim vantage_test_support)
# The lidar-degraded `narrow` room: ICP from drifted odometry against NDT from an IMU-integrated guess.
vantage_unit_test(registration_narrow_test vantage_registration vantage_sim vantage_agent vantage_test_support)

# The service binding, driven over loopback with simulated scans.
vantage_unit_test(registration_server_test vantage_rpc vantage_registration vantage_sim vantage_test_support
                  DEFINITIONS VANTAGE_REGISTRATION_BINARY="$<TARGET_FILE:vantage-registration>"
                  RUNS vantage-registration)
