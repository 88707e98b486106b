# Benchmarks: one folder per area (sim, registration, nbv, mission, planes), each with its own CMakeLists. They print
# tables and are run by hand or by `make bench`, never as pass/fail tests.
foreach(area sim registration nbv mission planes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
