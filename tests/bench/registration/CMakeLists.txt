# Registration benchmark: Vantage's ICP against PCL's ICP, GICP and NDT on simulated scans. PCL stays inside
# pcl_baselines.cpp (its registration headers compile slowly); VTK, pulled in by PCL's config, needs the C language
# the project already declares.
find_package(PCL 1.13 REQUIRED COMPONENTS common registration kdtree search)
add_library(vantage_pcl_baselines STATIC pcl_baselines.cpp)
target_include_directories(vantage_pcl_baselines SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(vantage_pcl_baselines PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(vantage_pcl_baselines PUBLIC Eigen3::Eigen PRIVATE ${PCL_LIBRARIES})
vantage_warnings(vantage_pcl_baselines)
# GCC 12 flags PCL's own NDT/ICP templates (Eigen SVD, SSE loads) as it inlines them here; the code is not ours.
target_compile_options(vantage_pcl_baselines PRIVATE -Wno-maybe-uninitialized -Wno-array-bounds)

add_executable(registration_bench registration_bench.cpp)
target_link_libraries(registration_bench PRIVATE vantage_pcl_baselines vantage_registration vantage_replay vantage_sim
                                                 vantage_wire vantage_rpc vantage_test_support TBB::tbb)
vantage_warnings(registration_bench)
