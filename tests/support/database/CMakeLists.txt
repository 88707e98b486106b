# A throwaway PostgreSQL for the tests (scripts/pg-start.sh) unless VANTAGE_TEST_DATABASE_URL names one, and the
# fixture that gives each test an empty, migrated store over it.
add_library(vantage_test_database STATIC test_database.cpp)
target_include_directories(vantage_test_database PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(vantage_test_database PUBLIC vantage_mission_store PkgConfig::PQXX GTest::gtest)
vantage_warnings(vantage_test_database)
