# The ground-truth evaluator: coverage, registration errors, and the mission report.
add_library(vantage_eval STATIC
  coverage.cpp raster_coverage.cpp sampled_surface.cpp viewpoints.cpp visibility.cpp errors.cpp report.cpp)
target_include_directories(vantage_eval PUBLIC ${PROJECT_SOURCE_DIR}/edge-agent)
target_link_libraries(vantage_eval PUBLIC vantage_sim PRIVATE vantage_geometry TBB::tbb nlohmann_json::nlohmann_json)
# The plane map's ground truth (planar regions of the mesh, their visible part) and the paper's indexes; the
# building model's Plane and polygon measures come from the thermal-model library.
target_sources(vantage_eval PRIVATE plane_ground_truth.cpp plane_indexes.cpp)
# The thermal cloud against the true surface temperatures (issue 11).
target_sources(vantage_eval PRIVATE thermal_score.cpp)
target_link_libraries(vantage_eval PUBLIC vantage_thermal_model)
vantage_warnings(vantage_eval)

add_executable(vantage-eval ${PROJECT_SOURCE_DIR}/edge-agent/tools/eval_main.cpp eval_thermal.cpp replay_report.cpp)
target_link_libraries(vantage-eval PRIVATE vantage_auth vantage_eval vantage_sim vantage_replay vantage_rpc vantage_thermal_model_server
                      nlohmann_json::nlohmann_json)
vantage_warnings(vantage-eval)

add_executable(vantage-sim-scan ${PROJECT_SOURCE_DIR}/edge-agent/tools/sim_scan_main.cpp)
target_link_libraries(vantage-sim-scan PRIVATE vantage_eval vantage_sim vantage_wire vantage_rpc)
vantage_warnings(vantage-sim-scan)

add_executable(vantage-world-obj ${PROJECT_SOURCE_DIR}/edge-agent/tools/world_obj_main.cpp)
target_link_libraries(vantage-world-obj PRIVATE vantage_sim vantage_rpc)
vantage_warnings(vantage-world-obj)

vantage_unit_test(eval_coverage_test vantage_eval)
vantage_unit_test(eval_errors_test vantage_eval)
vantage_unit_test(eval_visibility_test vantage_eval)
vantage_unit_test(eval_report_test vantage_eval nlohmann_json::nlohmann_json)
vantage_unit_test(eval_planes_ground_truth_test vantage_eval)
vantage_unit_test(eval_planes_indexes_test vantage_eval)
