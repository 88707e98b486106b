add_executable(vantage-ctl vantage_ctl.cpp)
target_link_libraries(vantage-ctl PRIVATE vantage_common)
vantage_warnings(vantage-ctl)
