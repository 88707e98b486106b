# The building model (thermal-model service): lib/ holds the parametric expression map (wall-climbing paper III.B,
# one file per step) and, later, the thermal model; server/ the gRPC binding.
add_library(vantage_thermal_model STATIC lib/src/plane.cpp)
target_include_directories(vantage_thermal_model PUBLIC lib/include PRIVATE lib/src)
target_link_libraries(vantage_thermal_model PUBLIC vantage_geometry Eigen3::Eigen TBB::tbb)
vantage_warnings(vantage_thermal_model)

# --- segmentation and the incremental map: voxel filter, outlier removal, normals, region growing, RANSAC,
# --- projection, merging, labels, PlaneMap
target_sources(vantage_thermal_model PRIVATE
  lib/src/voxel_map.cpp
  lib/src/voxel_filter.cpp
  lib/src/voxel_neighbourhoods.cpp
  lib/src/statistical_outlier_removal.cpp
  lib/src/normal_estimation.cpp
  lib/src/region_growing.cpp
  lib/src/ransac_plane.cpp
  lib/src/plane_support.cpp
  lib/src/plane_merging.cpp
  lib/src/plane_outline.cpp
  lib/src/plane_labels.cpp
  lib/src/plane_map_settings.cpp
  lib/src/plane_map_update.cpp
  lib/src/plane_map.cpp)
find_package(absl REQUIRED)
target_link_libraries(vantage_thermal_model PUBLIC absl::flat_hash_map absl::flat_hash_set)

# --- polygons: concave hull, Douglas–Peucker, area, containment, triangulation
target_sources(vantage_thermal_model PRIVATE lib/src/plane_projection.cpp lib/src/concave_hull.cpp
  lib/src/douglas_peucker.cpp lib/src/polygon_measures.cpp lib/src/polygon_triangulation.cpp)

# --- unit tests of the segmentation and the map
foreach(module room walls noise incremental settings)
  vantage_unit_test(thermal_planes_${module}_test vantage_thermal_model)
endforeach()


# --- unit tests of the polygons
foreach(step projection measures triangulation hull simplify random)
  vantage_unit_test(thermal_polygon_${step}_test vantage_thermal_model)
endforeach()


# --- the gRPC server (vantage-thermal-model) and its tests

add_library(vantage_thermal_model_server STATIC server/model_conversion.cpp server/settings_flags.cpp
  server/thermal_conversion.cpp server/mission_thermal.cpp server/scan_temperatures.cpp
  server/camera_calibration_request.cpp server/thermal_results.cpp)
target_include_directories(vantage_thermal_model_server PUBLIC server)
target_link_libraries(vantage_thermal_model_server PUBLIC vantage_thermal_model vantage_wire vantage_rpc)
vantage_warnings(vantage_thermal_model_server)

add_executable(vantage-thermal-model server/main.cpp)
target_link_libraries(vantage-thermal-model PRIVATE vantage_thermal_model_server)
vantage_warnings(vantage-thermal-model)

# The service binding, driven over loopback (label process), and the conversion alone.
vantage_unit_test(thermal_model_server_test vantage_thermal_model_server vantage_test_support
  DEFINITIONS VANTAGE_THERMAL_MODEL_BINARY="$<TARGET_FILE:vantage-thermal-model>" RUNS vantage-thermal-model)

# --- the service's thermal part (issue 11): shots + calibration in AddScan, Calibrate, GetThermal, over the binary
vantage_unit_test(thermal_service_test vantage_thermal_model_server vantage_test_support
  DEFINITIONS VANTAGE_THERMAL_MODEL_BINARY="$<TARGET_FILE:vantage-thermal-model>" RUNS vantage-thermal-model)

# --- the thermal voxel model, orthoimages, anomalies and doors (issue 11, h-thermal). libpng (Debian's libpng-dev)
# --- writes the orthoimages: the one PNG encoder every Debian has, its simplified png_image API needs no setjmp.
find_package(PNG REQUIRED)
target_sources(vantage_thermal_model PRIVATE
  lib/src/thermal_voxel_model.cpp
  lib/src/orthoimage.cpp
  lib/src/orthoimage_font.cpp
  lib/src/png_writer.cpp
  lib/src/anomalies_baseline.cpp
  lib/src/anomalies.cpp
  lib/src/doors.cpp
  lib/src/doors_rooms.cpp
  lib/src/doors_room_coverage.cpp)
target_link_libraries(vantage_thermal_model PUBLIC PNG::PNG)
foreach(module model)
  vantage_unit_test(thermal_voxels_${module}_test vantage_thermal_model)
endforeach()
foreach(module render)
  vantage_unit_test(thermal_orthoimage_${module}_test vantage_thermal_model)
endforeach()
foreach(module planted)
  vantage_unit_test(thermal_anomalies_${module}_test vantage_thermal_model)
endforeach()
foreach(module openings)
  vantage_unit_test(thermal_doors_${module}_test vantage_thermal_model)
endforeach()

# --- calibration and the 360° thermal point cloud (issue 11): the head's rotation, target detection, normalized DLT
# --- with Levenberg–Marquardt refinement, vignetting estimation, z-buffered projection of scans into shots and fusion
target_sources(vantage_thermal_model PRIVATE
  lib/src/thermal_shot.cpp
  lib/src/target_detection.cpp
  lib/src/calibration.cpp
  lib/src/calibration_refinement.cpp
  lib/src/vignetting_estimation.cpp
  lib/src/thermal_cloud_zbuffer.cpp
  lib/src/thermal_cloud_normals.cpp
  lib/src/thermal_cloud.cpp)

# --- unit tests of the calibration and the thermal cloud (on the simulator's worlds, scanner and camera)
vantage_unit_test(thermal_calibration_degenerate_test vantage_thermal_model)
foreach(test thermal_calibration_targets_test thermal_vignetting_flat_test thermal_cloud_occlusion_test
             thermal_calibration_lab_test thermal_anomalies_world_test thermal_calibration_matching_test)
  vantage_unit_test(${test} vantage_thermal_model vantage_sim)
endforeach()
