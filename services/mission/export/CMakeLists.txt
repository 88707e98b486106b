# Survey exports of a mission's registered scans (LAS 1.4, E57): plain data in, files out; Eigen and the geometry
# library only, no protobuf, database or network, so the mission service, vantage-ctl or a tool can link it.
add_library(vantage_mission_export STATIC
  survey_scan.cpp
  partial_file.cpp
  las_writer.cpp
  crc32c.cpp
  e57_pages.cpp
  e57_compressed_vector.cpp
  e57_xml.cpp
  e57_writer.cpp)
target_include_directories(vantage_mission_export PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(vantage_mission_export PUBLIC vantage_geometry)
vantage_warnings(vantage_mission_export)

# Each file read back by its independent reader from npm (tests/node/read_exports.mjs).
vantage_unit_test(mission_export_test vantage_mission_export nlohmann_json::nlohmann_json)
