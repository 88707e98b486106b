# nlohmann-json reads the small side files that map a mesh file's names to classes.
find_package(nlohmann_json 3 REQUIRED)

# Simulated worlds and drivers (scanner, base) behind the driver interfaces.
add_library(vantage_sim STATIC
  surface_class.cpp mesh.cpp floor_grid.cpp world.cpp two_rooms.cpp surface_sampling.cpp thermal_field.cpp
  box_model.cpp building.cpp corridor_building.cpp lab.cpp basement.cpp narrow.cpp hall.cpp
  sweep.cpp huge_pages.cpp mesh_file.cpp obj_reader.cpp ply_mesh.cpp stl_reader.cpp mesh_world.cpp
  motion.cpp sim_imu.cpp sim_lidar.cpp calibration_target.cpp ray_caster.cpp sim_scanner.cpp sim_thermal_camera.cpp sim_base.cpp)
target_include_directories(vantage_sim PUBLIC ${PROJECT_SOURCE_DIR}/edge-agent)
target_link_libraries(vantage_sim PUBLIC vantage_geometry Eigen3::Eigen PRIVATE vantage_wire embree TBB::tbb nlohmann_json::nlohmann_json)
vantage_warnings(vantage_sim)

vantage_unit_test(sim_world_test vantage_sim)
vantage_unit_test(sim_building_test vantage_sim)
vantage_unit_test(sim_mesh_file_test vantage_sim)
vantage_unit_test(sim_ray_caster_test vantage_sim)
vantage_unit_test(sim_scanner_test vantage_sim TBB::tbb)
vantage_unit_test(sim_base_test vantage_sim)
vantage_unit_test(sim_thermal_camera_test vantage_sim TBB::tbb)
vantage_unit_test(sim_imu_test vantage_sim)
vantage_unit_test(sim_lidar_test vantage_sim TBB::tbb)
