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
# A library's sources compile in batches of eight, one translation unit each: most of a file's compile time is parsing
# Eigen, the standard library and the generated messages, which a batch parses once (thermal-model's first eight files:
# 85 s of CPU one by one, 30 s as one batch). Test binaries have one source each, so this changes only the libraries.
option(VANTAGE_UNITY_BUILD "Compile each library's sources in batches (faster clean builds)" ON)
set(CMAKE_UNITY_BUILD ${VANTAGE_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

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

# One test file = one ctest test, tests/unit/<name>.cpp, registered by the module it tests; labelled `unit` unless
# tests/test_kinds.cmake lists it as needing a database, a process or a socket. The files of one folder compile into
# one binary, vantage_<folder>_tests, in unity batches (a test file is mostly parsing gtest and Eigen, which a batch
# parses once), and each file's test runs that binary on its own tests only (--gtest_filter, the names read from the
# file here), so a test's name, labels and outcome are its file's alone. A file declaring no test stops the
# configuration.
#   vantage_unit_test(name library... [DEFINITIONS definition...] [RUNS target...] [SYSTEM_INCLUDES dir...])
# DEFINITIONS and SYSTEM_INCLUDES apply to the folder's binary; RUNS names the binaries the test starts.
function(vantage_unit_test name)
  cmake_parse_arguments(PARSE_ARGV 1 test "" "" "DEFINITIONS;RUNS;SYSTEM_INCLUDES")
  set(source ${PROJECT_SOURCE_DIR}/tests/unit/${name}.cpp)
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  string(REPLACE "-" "_" folder ${folder})
  set(binary vantage_${folder}_tests)
  if(NOT TARGET ${binary})
    add_executable(${binary})
    target_link_libraries(${binary} PRIVATE GTest::gtest_main)
    vantage_warnings(${binary})
  endif()
  target_sources(${binary} PRIVATE ${source})
  target_link_libraries(${binary} PRIVATE ${test_UNPARSED_ARGUMENTS})
  target_compile_definitions(${binary} PRIVATE ${test_DEFINITIONS})
  target_include_directories(${binary} SYSTEM PRIVATE ${test_SYSTEM_INCLUDES})
  if(test_RUNS)
    add_dependencies(${binary} ${test_RUNS})
  endif()

  # The file's tests, as gtest names them: Suite.Test, typed Suite/0.Test, value-parameterized Prefix/Suite.Test/0.
  file(READ ${source} text)
  set(space "[ \t\r\n]*")
  string(REGEX MATCHALL "(TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P)\\(${space}[A-Za-z0-9_]+${space},${space}[A-Za-z0-9_]+"
         declarations "${text}")
  set(filter "")
  foreach(declaration ${declarations})
    string(REGEX REPLACE "^([A-Z_]+)\\(${space}([A-Za-z0-9_]+)${space},${space}([A-Za-z0-9_]+)$" "\\1;\\2;\\3" parts
           "${declaration}")
    list(GET parts 0 kind)
    list(GET parts 1 suite)
    list(GET parts 2 test)
    if(kind MATCHES "^TYPED_TEST")
      string(APPEND filter "${suite}/*.${test}:")
    elseif(kind STREQUAL "TEST_P")
      string(APPEND filter "*/${suite}.${test}/*:")
    else()
      string(APPEND filter "${suite}.${test}:")
    endif()
  endforeach()
  if(NOT filter)
    message(FATAL_ERROR "${source}: no TEST, TEST_F or TEST_P found")
  endif()

  add_test(NAME ${name} COMMAND ${binary} --gtest_filter=${filter})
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
