# Who is calling: bearer tokens kept as SHA-256 digests, the roles they carry, and the check every gRPC method and
# REST call makes before it does anything (DESIGN §7).
find_package(OpenSSL REQUIRED)
add_library(vantage_auth STATIC src/token.cpp src/principal.cpp src/static_tokens.cpp src/authorize.cpp
                                src/grpc_auth.cpp src/secret.cpp src/service_token.cpp)
target_include_directories(vantage_auth PUBLIC include)
target_link_libraries(vantage_auth PUBLIC gRPC::grpc++ PRIVATE OpenSSL::Crypto)
vantage_warnings(vantage_auth)

vantage_unit_test(auth_token_test vantage_auth)
vantage_unit_test(auth_authorize_test vantage_auth)
vantage_unit_test(auth_service_token_test vantage_auth)
