# Every test helper that needs no database, in one place: service processes on loopback, simulated worlds, missions
# and scan sequences. Header-only: each test links the libraries of the helpers it uses.
add_library(vantage_test_support INTERFACE)
target_include_directories(vantage_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)

# A reflection client (reflection_client.hpp) for the tests that enumerate a server's methods: the protocol's
# messages, generated at build time like proto/.
set(reflection_out ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${reflection_out}/reflection)
add_custom_command(
  OUTPUT ${reflection_out}/reflection/reflection_messages.pb.cc ${reflection_out}/reflection/reflection_messages.pb.h
  COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR} --cpp_out=${reflection_out}
          ${CMAKE_CURRENT_SOURCE_DIR}/reflection/reflection_messages.proto
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reflection/reflection_messages.proto
  COMMENT "protoc reflection_messages.proto")
add_library(vantage_test_reflection STATIC ${reflection_out}/reflection/reflection_messages.pb.cc)
target_include_directories(vantage_test_reflection PUBLIC ${reflection_out} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(vantage_test_reflection PUBLIC protobuf::libprotobuf gRPC::grpc++ vantage_auth)
