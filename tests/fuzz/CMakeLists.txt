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
add_custom_target(vantage_fuzzers DEPENDS fuzz_point_cloud_codec fuzz_thermal_shot_codec fuzz_ply_reader
                  fuzz_map_snapshot fuzz_request_target fuzz_mission_settings_json)
