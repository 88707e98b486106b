# The replay drivers: real scans from a folder (PLY, PCD, plain x y z text) with a pose prior per scan, behind the
# scanner and base interfaces, so a mission can run on data no simulator produced.
# PCL's io reads PCD files (pcd.cpp only: its headers are heavy).
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
add_library(vantage_replay STATIC pcd.cpp xyz_text.cpp scan_file.cpp pose_prior.cpp replay_folder.cpp
                                  replay_drivers.cpp)
target_include_directories(vantage_replay PUBLIC ${PROJECT_SOURCE_DIR}/edge-agent)
target_include_directories(vantage_replay SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(vantage_replay PUBLIC vantage_geometry Eigen3::Eigen PRIVATE vantage_wire pcl_io pcl_common)
vantage_warnings(vantage_replay)

vantage_unit_test(replay_formats_test vantage_replay vantage_test_support pcl_io pcl_common SYSTEM_INCLUDES ${PCL_INCLUDE_DIRS})
vantage_unit_test(replay_drivers_test vantage_replay vantage_wire vantage_test_support)
