# Wire formats: the point cloud codec, proto <-> geometry conversions, PLY files, the plane model's JSON and OBJ.
find_package(ZLIB REQUIRED)
add_library(vantage_wire STATIC src/codec.cpp src/pose_conversion.cpp src/ply.cpp src/planes_files.cpp
                                 src/thermal_shot_codec.cpp src/zstd_frame.cpp)
# The thermal shot codec converts to the thermal model's plain, header-only ThermalShot; only its include directory is
# used (no link to the thermal-model library, which sits above wire).
target_include_directories(vantage_wire PUBLIC include ${PROJECT_SOURCE_DIR}/services/thermal-model/lib/include)
target_link_libraries(vantage_wire PUBLIC vantage_geometry vantage_proto PRIVATE zstd::libzstd_shared ZLIB::ZLIB
                      nlohmann_json::nlohmann_json)
vantage_warnings(vantage_wire)

vantage_unit_test(common_ply_test vantage_wire)
vantage_unit_test(common_planes_files_test vantage_wire nlohmann_json::nlohmann_json)
target_sources(vantage_wire PRIVATE src/thermal_files.cpp)  # --- the thermal results files (issue 11)
