# Module unit tests are registered by each module's CMakeLists; shared ones and the integration tests live here.
add_subdirectory(support/database)
vantage_unit_test(codec_test vantage_wire)
vantage_unit_test(codec_thermal_test vantage_wire)

# The whole stack on loopback with a real PostgreSQL (see the script's header for what it asserts).
add_test(NAME integration_mission
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/integration/mission_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(integration_mission PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 1500
                     LABELS integration)

# The thermal-model service killed mid-mission: its final planes equal an uninterrupted mission's (see the script).
add_test(NAME integration_thermal_model_restart
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/integration/thermal_model_restart_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(integration_thermal_model_restart PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     TIMEOUT 1600 LABELS integration)

# The dashboard in a real browser (Debian's chromium via playwright-core) against the whole stack, while a mission
# runs (see tests/web/dashboard.test.mjs for what it asserts).
add_test(NAME web_dashboard COMMAND bash ${PROJECT_SOURCE_DIR}/tests/web/dashboard_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(web_dashboard PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 400
                     LABELS "browser;integration")
# The same with the robot's thermal camera: a calibration mission, then the mission; the page colours its thermal
# cloud by temperature with a °C legend.
add_test(NAME web_dashboard_thermal
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/web/dashboard_test.sh ${CMAKE_BINARY_DIR}/bin --thermal)
set_tests_properties(web_dashboard_thermal PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 600
                     LABELS "browser;integration")

add_subdirectory(support)
add_subdirectory(bench)

# Who may call the registration, nbv, thermal-model and mission binaries (processes on loopback): every method enumerated by
# reflection and called anonymously, with a wrong token and with the service token; health anonymous; reflection off
# unless enabled; no start without a service token. Then TLS and mutual TLS with a throwaway CA made by openssl.
vantage_unit_test(service_auth_test vantage_rpc vantage_grpc vantage_test_support vantage_test_reflection
  vantage_test_database
  DEFINITIONS VANTAGE_REGISTRATION_BINARY="$<TARGET_FILE:vantage-registration>"
              VANTAGE_NBV_BINARY="$<TARGET_FILE:vantage-nbv>"
              VANTAGE_THERMAL_MODEL_BINARY="$<TARGET_FILE:vantage-thermal-model>"
              VANTAGE_MISSION_BINARY="$<TARGET_FILE:vantage-mission>"
  RUNS vantage-registration vantage-nbv vantage-thermal-model vantage-mission)
vantage_unit_test(service_tls_test vantage_rpc vantage_grpc vantage_test_support
  DEFINITIONS VANTAGE_THERMAL_MODEL_BINARY="$<TARGET_FILE:vantage-thermal-model>" RUNS vantage-thermal-model)
