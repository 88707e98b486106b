# The replay drivers: real scans from a folder (PLY, PCD, plain x y z text) with a pose prior per scan, behind the
# scanner and base interfaces, so a mission can run on data no simulator produced.
add_library(vantage_replay STATIC pcd.cpp xyz_text.cpp scan_file.cpp pose_prior.cpp replay_folder.cpp
                                  replay_drivers.cpp)
target_include_directories(vantage_replay PUBLIC ${PROJECT_SOURCE_DIR}/edge-agent)
target_link_libraries(vantage_replay PUBLIC vantage_geometry Eigen3::Eigen PRIVATE vantage_wire)
vantage_warnings(vantage_replay)

vantage_unit_test(replay_formats_test vantage_replay)
vantage_unit_test(replay_drivers_test vantage_replay vantage_wire)
