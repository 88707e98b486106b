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
