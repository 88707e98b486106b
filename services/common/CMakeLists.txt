# Three layers, each linking only the one below it: geometry (Eigen and numeric libraries: what the algorithm libraries
# may see), wire (geometry <-> the generated protobuf types), rpc (gRPC plumbing every service and client shares);
# auth (tokens, roles and the check every call makes) sits beside rpc.
add_subdirectory(geometry)
add_subdirectory(wire)
add_subdirectory(rpc)
add_subdirectory(auth)
