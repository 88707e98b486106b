# One proto source, generated at build time into one library every target links; nothing generated is committed.
file(GLOB VANTAGE_PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/vantage/v1/*.proto)
set(VANTAGE_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${VANTAGE_PROTO_OUT})
get_target_property(GRPC_CPP_PLUGIN gRPC::grpc_cpp_plugin LOCATION)

set(VANTAGE_PROTO_SRCS)
foreach(proto ${VANTAGE_PROTOS})
  get_filename_component(name ${proto} NAME_WE)
  set(base ${VANTAGE_PROTO_OUT}/vantage/v1/${name})
  add_custom_command(
    OUTPUT ${base}.pb.cc ${base}.pb.h ${base}.grpc.pb.cc ${base}.grpc.pb.h
    COMMAND protobuf::protoc
      --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
      --cpp_out=${VANTAGE_PROTO_OUT}
      --grpc_out=${VANTAGE_PROTO_OUT}
      --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN}
      ${proto}
    DEPENDS ${proto}
    COMMENT "protoc ${name}.proto")
  list(APPEND VANTAGE_PROTO_SRCS ${base}.pb.cc)
  list(APPEND VANTAGE_GRPC_SRCS ${base}.grpc.pb.cc)
endforeach()

# Two libraries from the one generation: the messages (protobuf only: what services/common/wire and the mission's lib/
# may see) and the service stubs (gRPC: what services/common/rpc, the servers and the clients add).
add_library(vantage_proto STATIC ${VANTAGE_PROTO_SRCS})
# protoc names each file's descriptor tables alike (schemas, file_default_instances), so its files cannot share a
# translation unit.
set_target_properties(vantage_proto PROPERTIES UNITY_BUILD OFF)
target_include_directories(vantage_proto PUBLIC ${VANTAGE_PROTO_OUT})
target_link_libraries(vantage_proto PUBLIC protobuf::libprotobuf)
add_library(vantage_grpc STATIC ${VANTAGE_GRPC_SRCS})
target_link_libraries(vantage_grpc PUBLIC vantage_proto gRPC::grpc++ gRPC::grpc++_reflection)
# Hand-written helpers over the generated code (enum values as the words people type).
target_include_directories(vantage_proto PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
