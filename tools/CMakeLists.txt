add_executable(vantage-ctl vantage_ctl.cpp thermal_commands.cpp token_commands.cpp)
target_link_libraries(vantage-ctl PRIVATE vantage_wire vantage_rpc vantage_auth)
vantage_warnings(vantage-ctl)
