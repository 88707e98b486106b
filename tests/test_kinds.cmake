# What each test needs, as ctest labels, in one place (included by the root CMakeLists before any test is registered):
#   unit         no process, no database, no network; the whole label runs in under a minute (`make unit-test`)
#   db           starts a throwaway PostgreSQL (the tests linking the mission testing library)
#   process      starts service binaries (a *_BINARY compile definition)
#   browser      drives the dashboard in Chromium
#   integration  several components together over loopback sockets (gRPC servers in the test, the whole stack)
# A vantage_unit_test named in none of the lists below is `unit`.
set(VANTAGE_DB_TESTS mission_store_test mission_store_thermal_test mission_gateway_test mission_rest_test
    mission_orchestrator_test mission_attack_table_test mission_auth_test service_auth_test)
set(VANTAGE_PROCESS_TESTS registration_server_test nbv_server_test thermal_model_server_test mission_orchestrator_test
    thermal_service_test mission_attack_table_test service_auth_test service_tls_test)
# The agent loop against a fake mission service (an in-process gRPC server on a loopback port), and the retry policy
# against a closed loopback port; the HTTP server against slow and greedy socket clients.
set(VANTAGE_INTEGRATION_TESTS agent_loop_test agent_missions_test agent_replay_test rpc_retry_test mission_http_server_test)
# The survey exports read back by Node (tests/node/read_exports.mjs: the npm LAS and E57 readers).
list(APPEND VANTAGE_PROCESS_TESTS mission_export_test)

# The labels of the test `name`, from the lists above.
function(vantage_test_labels name out_variable)
  set(labels "")
  foreach(kind db process integration)
    string(TOUPPER ${kind} list_name)
    if(name IN_LIST VANTAGE_${list_name}_TESTS)
      list(APPEND labels ${kind})
    endif()
  endforeach()
  if(NOT labels)
    set(labels unit)
  endif()
  set(${out_variable} "${labels}" PARENT_SCOPE)
endfunction()
