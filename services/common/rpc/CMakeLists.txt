# What every gRPC server and client of Vantage shares: server start-up with health (and reflection where enabled),
# channels that carry a token and TLS, the security flags, the retry policy, the exception -> status mapping, the
# per-mission cache, command-line flags.
add_library(vantage_rpc STATIC src/flags.cpp src/grpc_server.cpp src/channel.cpp src/pem_file.cpp
                               src/security_flags.cpp src/retry.cpp src/status.cpp)
target_include_directories(vantage_rpc PUBLIC include)
target_link_libraries(vantage_rpc PUBLIC vantage_wire vantage_grpc vantage_auth gRPC::grpc++ spdlog::spdlog
                                  PRIVATE gRPC::grpc++_reflection)
vantage_warnings(vantage_rpc)

vantage_unit_test(rpc_flags_test vantage_rpc)
vantage_unit_test(rpc_status_test vantage_rpc)
vantage_unit_test(rpc_per_mission_cache_test vantage_rpc)
# The retry policy against a closed loopback port (label integration: it dials a socket).
vantage_unit_test(rpc_retry_test vantage_rpc)
