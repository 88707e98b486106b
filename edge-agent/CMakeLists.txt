# Edge agent: drivers (interfaces, header-only), the simulated world and drivers, the evaluator and the agent loop.
# Each part keeps its own CMakeLists so it can grow on its own.
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(agent)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/replay/CMakeLists.txt)
  add_subdirectory(replay)  # the replay scanner driver for real scans
endif()

