# The building model (thermal-model service): lib/ holds the parametric expression map (wall-climbing paper III.B,
# one file per step) and, later, the thermal model; server/ the gRPC binding.
add_library(vantage_thermal_model STATIC lib/src/plane.cpp)
target_include_directories(vantage_thermal_model PUBLIC lib/include PRIVATE lib/src)
target_link_libraries(vantage_thermal_model PUBLIC vantage_geometry Eigen3::Eigen TBB::tbb)
vantage_warnings(vantage_thermal_model)

# --- segmentation and the incremental map: voxel filter, outlier removal, normals, region growing, RANSAC,
# --- projection, merging, labels, PlaneMap
target_sources(vantage_thermal_model PRIVATE)

# --- polygons: concave hull, Douglas–Peucker, area, containment, triangulation
target_sources(vantage_thermal_model PRIVATE)

# --- unit tests of the segmentation and the map


# --- unit tests of the polygons


# --- the gRPC server (vantage-thermal-model) and its tests

add_library(vantage_thermal_model_server STATIC server/model_conversion.cpp server/settings_flags.cpp)
target_include_directories(vantage_thermal_model_server PUBLIC server)
target_link_libraries(vantage_thermal_model_server PUBLIC vantage_thermal_model vantage_wire vantage_rpc)
vantage_warnings(vantage_thermal_model_server)

add_executable(vantage-thermal-model server/main.cpp)
target_link_libraries(vantage-thermal-model PRIVATE vantage_thermal_model_server)
vantage_warnings(vantage-thermal-model)

# The service binding, driven over loopback (label process), and the conversion alone.
vantage_unit_test(thermal_model_server_test vantage_thermal_model_server vantage_test_support)
target_compile_definitions(thermal_model_server_test PRIVATE
  VANTAGE_THERMAL_MODEL_BINARY="$<TARGET_FILE:vantage-thermal-model>")
add_dependencies(thermal_model_server_test vantage-thermal-model)
