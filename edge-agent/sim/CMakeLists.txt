# The simulated robot, in four parts: mesh_io/ (triangle meshes, their surface classes, mesh files), worlds/ (the
# buildings and what stands in them), sensors/ (ray caster, scanner, lidar, IMU, thermal camera) and base/ (the
# wheeled base and its motion). One library: the parts are small and always used together.
# Assimp reads the mesh formats the project does not read itself (IFC, glTF, COLLADA, FBX...).
find_package(assimp REQUIRED)
add_library(vantage_sim STATIC
  mesh_io/surface_class.cpp mesh_io/mesh.cpp mesh_io/surface_sampling.cpp mesh_io/mesh_file.cpp mesh_io/obj_reader.cpp
  mesh_io/ply_mesh.cpp mesh_io/stl_reader.cpp mesh_io/assimp_reader.cpp
  worlds/floor_grid.cpp worlds/world.cpp worlds/two_rooms.cpp worlds/thermal_field.cpp worlds/box_model.cpp
  worlds/building.cpp worlds/corridor_building.cpp worlds/lab.cpp worlds/basement.cpp worlds/narrow.cpp worlds/hall.cpp
  worlds/mesh_class_map.cpp worlds/mesh_world.cpp worlds/calibration_target.cpp
  worlds/thermal_side_file.cpp
  sensors/sweep.cpp sensors/huge_pages.cpp sensors/ray_caster.cpp sensors/sim_scanner.cpp sensors/sim_lidar.cpp
  sensors/sim_imu.cpp sensors/sim_thermal_camera.cpp sensors/sim_flat_target.cpp
  base/motion.cpp base/sim_base.cpp)
target_include_directories(vantage_sim PUBLIC ${PROJECT_SOURCE_DIR}/edge-agent)
target_link_libraries(vantage_sim PUBLIC vantage_geometry Eigen3::Eigen PRIVATE vantage_wire embree TBB::tbb assimp::assimp
                                                               nlohmann_json::nlohmann_json)
vantage_warnings(vantage_sim)

vantage_unit_test(sim_world_test vantage_sim vantage_test_support)
vantage_unit_test(sim_building_test vantage_sim vantage_test_support)
vantage_unit_test(sim_mesh_file_test vantage_sim vantage_test_support)
vantage_unit_test(sim_ray_caster_test vantage_sim)
vantage_unit_test(sim_scanner_test vantage_sim TBB::tbb)
vantage_unit_test(sim_base_test vantage_sim)
vantage_unit_test(sim_thermal_camera_test vantage_sim TBB::tbb)
vantage_unit_test(sim_imu_test vantage_sim)
vantage_unit_test(sim_lidar_test vantage_sim TBB::tbb)
vantage_unit_test(sim_thermal_patches_test vantage_sim)
