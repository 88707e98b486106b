cmake_minimum_required(VERSION 3.25)
# C is declared because PCL's CMake config pulls in VTK, whose MPI target needs the C language (DESIGN §9).
project(vantage C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Every executable (services, agent, tools, tests) lands in build/bin, where the scripts look for them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(VANTAGE_WERROR "Treat warnings as errors" ON)

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(spdlog REQUIRED)
find_package(zstd REQUIRED)
find_package(nanoflann REQUIRED)
find_package(TBB REQUIRED)
find_package(octomap REQUIRED)
find_package(embree 3 REQUIRED)
find_package(GTest REQUIRED)
# nlohmann-json: the mesh files' class side files and the evaluator's summary.json.
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)

# Warnings for Vantage's own code only (generated protobuf code is compiled without them).
function(vantage_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wconversion)
  if(VANTAGE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

enable_testing()
include(tests/test_kinds.cmake)

# One test file = one test binary: tests/unit/<name>.cpp, registered by the module it tests; labelled `unit` unless
# tests/test_kinds.cmake lists it as needing a database, a process or a socket.
function(vantage_unit_test name)
  add_executable(${name} ${PROJECT_SOURCE_DIR}/tests/unit/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  vantage_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  vantage_test_labels(${name} labels)
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 600 LABELS "${labels}")
endfunction()

add_subdirectory(proto)
add_subdirectory(services/common)
add_subdirectory(services/registration)
add_subdirectory(services/nbv)
add_subdirectory(services/thermal-model)
add_subdirectory(services/mission)
add_subdirectory(edge-agent)
add_subdirectory(tools)
add_subdirectory(tests)
include(cmake/Layering.cmake)
