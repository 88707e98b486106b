# Wire formats: the point cloud codec, proto <-> geometry conversions, PLY files.
find_package(ZLIB REQUIRED)
add_library(vantage_wire STATIC src/codec.cpp src/pose_conversion.cpp src/ply.cpp)
target_include_directories(vantage_wire PUBLIC include)
target_link_libraries(vantage_wire PUBLIC vantage_geometry vantage_proto PRIVATE zstd::libzstd_shared ZLIB::ZLIB)
vantage_warnings(vantage_wire)

vantage_unit_test(common_ply_test vantage_wire)
