find_package(ZLIB REQUIRED)
add_library(vantage_common STATIC src/pose.cpp src/codec.cpp src/flags.cpp src/logging.cpp src/grpc_server.cpp src/point_cloud_ops.cpp src/ply.cpp src/file_names.cpp)
target_include_directories(vantage_common PUBLIC include)
target_link_libraries(vantage_common PUBLIC vantage_proto Eigen3::Eigen spdlog::spdlog PRIVATE zstd::libzstd_shared ZLIB::ZLIB)
vantage_warnings(vantage_common)

vantage_unit_test(common_ply_test vantage_common)
