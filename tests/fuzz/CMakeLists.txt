# libFuzzer targets (Debian's clang), built only in the fuzz build that scripts/fuzz.sh configures (clang,
# -fsanitize=address,undefined,fuzzer-no-link): `make fuzz`, and `make test` for 20 s each. One file a target; each
# feeds the bytes to one reader of outside input and allows only that reader's documented error.
function(vantage_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

vantage_fuzzer(fuzz_point_cloud_codec vantage_wire zstd::libzstd_shared)
vantage_fuzzer(fuzz_thermal_shot_codec vantage_wire zstd::libzstd_shared)
vantage_fuzzer(fuzz_ply_reader vantage_wire)
vantage_fuzzer(fuzz_map_snapshot vantage_nbv zstd::libzstd_shared)
# The target parser alone: the HTTP library would bring the mission's gRPC, store and PostgreSQL into this build.
vantage_fuzzer(fuzz_request_target)
target_sources(fuzz_request_target PRIVATE ${PROJECT_SOURCE_DIR}/services/mission/http/request_target.cpp)
target_include_directories(fuzz_request_target PRIVATE ${PROJECT_SOURCE_DIR}/services)
vantage_fuzzer(fuzz_mission_settings_json vantage_mission_lib)

# The file readers of the replay and the mesh worlds, each from its own sources: their libraries would bring the
# simulator's ray caster (Embree, TBB, Assimp) and the replay drivers into this build.
function(vantage_file_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 fuzzer "" "" "SOURCES;LIBRARIES")
  vantage_fuzzer(${name} ${fuzzer_LIBRARIES})
  list(TRANSFORM fuzzer_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/edge-agent/)
  target_sources(${name} PRIVATE ${fuzzer_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/edge-agent)
endfunction()
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
vantage_file_fuzzer(fuzz_pcd_reader SOURCES replay/pcd.cpp LIBRARIES vantage_geometry pcl_io pcl_common)
target_include_directories(fuzz_pcd_reader SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
vantage_file_fuzzer(fuzz_xyz_reader SOURCES replay/xyz_text.cpp LIBRARIES vantage_geometry)
set(mesh_sources sim/mesh_io/mesh.cpp sim/mesh_io/surface_class.cpp)
vantage_file_fuzzer(fuzz_obj_reader SOURCES sim/mesh_io/obj_reader.cpp ${mesh_sources} LIBRARIES Eigen3::Eigen)
vantage_file_fuzzer(fuzz_stl_reader SOURCES sim/mesh_io/stl_reader.cpp ${mesh_sources} LIBRARIES Eigen3::Eigen)
vantage_file_fuzzer(fuzz_mesh_side_file SOURCES sim/worlds/mesh_class_map.cpp sim/worlds/thermal_side_file.cpp
                    ${mesh_sources} LIBRARIES Eigen3::Eigen nlohmann_json::nlohmann_json)

add_custom_target(vantage_fuzzers DEPENDS fuzz_point_cloud_codec fuzz_thermal_shot_codec fuzz_ply_reader
                  fuzz_map_snapshot fuzz_request_target fuzz_mission_settings_json fuzz_pcd_reader fuzz_xyz_reader
                  fuzz_obj_reader fuzz_stl_reader fuzz_mesh_side_file)
