# Point clouds, poses, voxel keys, the kd-tree, IMU integration: no protobuf, no gRPC, no database, no network
# (scripts/check-layering.sh checks it), so services/*/lib can link it and stay pure.
find_package(absl REQUIRED)
add_library(vantage_geometry STATIC
  src/file_names.cpp
  src/imu_integration.cpp
  src/kdtree.cpp
  src/logging.cpp
  src/point_cloud_ops.cpp
  src/pose.cpp
  src/statistics.cpp
  src/voxel_key.cpp)
target_include_directories(vantage_geometry PUBLIC include)
# Abseil for its flat hash set (voxel sampling), nanoflann for the kd-tree; both appear in public headers' users.
target_link_libraries(vantage_geometry PUBLIC Eigen3::Eigen nanoflann::nanoflann spdlog::spdlog
                                       PRIVATE absl::flat_hash_set)
vantage_warnings(vantage_geometry)
