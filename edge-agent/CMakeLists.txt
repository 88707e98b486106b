# Edge agent: drivers (interfaces, header-only), the simulated world and drivers, the evaluator and the agent loop.
# Each part keeps its own CMakeLists so it can grow on its own.
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(agent)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/replay/CMakeLists.txt)
  add_subdirectory(replay)  # the replay scanner driver for real scans
endif()

# Every target of the edge agent (libraries, tools, tests) compiles clean of -Wconversion, and stays so.
foreach(part sim eval agent replay)
  get_property(targets DIRECTORY ${part} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    vantage_conversion_warnings(${target})
  endforeach()
endforeach()
