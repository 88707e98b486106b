# The parametric expression map on whole simulated missions per world: the plane map's precision against the mesh's
# ground-truth planes (the wall-climbing paper's dc, dv, a and more) and its update time per scan, with PCL's
# pipeline on the combined cloud as the baseline in the same run. PCL stays inside pcl_plane_pipeline.cpp (its
# segmentation and surface headers compile slowly, DESIGN §9).
find_package(PCL 1.13 REQUIRED COMPONENTS common filters features kdtree search sample_consensus segmentation surface)
add_library(vantage_pcl_plane_pipeline STATIC pcl_plane_pipeline.cpp)
target_include_directories(vantage_pcl_plane_pipeline SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(vantage_pcl_plane_pipeline PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(vantage_pcl_plane_pipeline PUBLIC vantage_thermal_model Eigen3::Eigen PRIVATE ${PCL_LIBRARIES})
vantage_warnings(vantage_pcl_plane_pipeline)

add_executable(plane_map_bench plane_map_bench.cpp bench_rows.cpp plane_scoring.cpp)
target_link_libraries(plane_map_bench PRIVATE vantage_pcl_plane_pipeline vantage_thermal_model vantage_eval vantage_nbv
                                              vantage_sim vantage_rpc vantage_test_support nlohmann_json::nlohmann_json)
vantage_warnings(plane_map_bench)
