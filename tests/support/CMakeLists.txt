# Every test helper that needs no database, in one place: service processes on loopback, simulated worlds, missions
# and scan sequences. Header-only: each test links the libraries of the helpers it uses.
add_library(vantage_test_support INTERFACE)
target_include_directories(vantage_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)
