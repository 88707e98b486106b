# The simulator's figures: the built-in worlds' sizes and the TLS's rays per second and points per preset.
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE vantage_sim vantage_geometry)
vantage_warnings(sim_bench)

