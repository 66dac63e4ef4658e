include(GoogleTest)

add_executable(soda_tests
  test_support.cpp
  classic_reference_test.cpp
  league_test.cpp
  model_xml_test.cpp
  utf8_test.cpp
  model_hash_test.cpp
  classic_rules_test.cpp
  link_forces_test.cpp
  broad_phase_test.cpp
  bout_test.cpp
  arena_test.cpp
  replay_test.cpp
  project_models_test.cpp
  cli_test.cpp
  cli_client_test.cpp
)
target_link_libraries(soda_tests PRIVATE sodasumo_cli_lib soda_common soda_warnings GTest::gtest_main
  pugixml::static ${XXHASH_STATIC} nlohmann_json::nlohmann_json Boost::headers Threads::Threads)
target_compile_definitions(soda_tests PRIVATE
  SODA_SHARED_MODELS="${SODA_SHARED_MODELS}"
  SODA_SHARED_REFERENCE="${SODA_SHARED_REFERENCE}"
  SODA_PROJECT_MODELS="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(soda_tests DISCOVERY_TIMEOUT 60)

# The variation operators, the batch runner and the GA (issue 15): their own
# binary, so working on them does not rebuild every suite.
add_executable(evolve_tests
  test_support.cpp
  variation_test.cpp
  evolve_test.cpp
  evolve_quality_test.cpp
)
target_link_libraries(evolve_tests PRIVATE sodasumo_cli_lib soda_common soda_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(evolve_tests PRIVATE
  SODA_SHARED_MODELS="${SODA_SHARED_MODELS}"
  SODA_SHARED_REFERENCE="${SODA_SHARED_REFERENCE}"
  SODA_PROJECT_MODELS="${CMAKE_SOURCE_DIR}/models"
  # The quality figure (15,000 bouts) is checked by the optimised builds only.
  $<$<BOOL:${SODA_SANITIZE}>:SODA_SANITIZED>)
gtest_discover_tests(evolve_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The real binary, as a user runs it: exit codes and one-line errors.
add_test(NAME cli.version COMMAND sodasumo --version)
add_test(NAME cli.validate_project_models COMMAND sh -c "$<TARGET_FILE:sodasumo> validate ${CMAKE_SOURCE_DIR}/models/*.xml")
add_test(NAME cli.unknown_command COMMAND sodasumo wrestle)
set_tests_properties(cli.unknown_command PROPERTIES WILL_FAIL TRUE)

# The server: its libraries, the real server on loopback, and the real binary.
if(SODA_BUILD_SERVER)
  add_executable(server_tests
    server/contract_recorder.cpp
    server/test_http.cpp
    server/test_websocket.cpp
    server/live_test.cpp
    server/server_fixture.cpp
    server/rating_test.cpp
    server/sql_connection_test.cpp
    server/season_machine_test.cpp
    server/store_test.cpp
    server/lease_test.cpp
    server/fleet_test.cpp
    server/relay_test.cpp
    server/fleet_parts_test.cpp
    server/ladder_store_test.cpp
    server/ladder_api_test.cpp
    server/api_test.cpp
    server/edges_test.cpp
    server/hostile_input_test.cpp
    server/crash_test.cpp
    server/server_flags_test.cpp
    server/openapi_test.cpp
    server/contract_coverage_test.cpp
    server/cli_e2e_test.cpp
    server/evolve_e2e_test.cpp
    server/league_schedule_test.cpp
    server/league_test.cpp
    server/league_crash_test.cpp
    server/league_cli_test.cpp
    server/limits_test.cpp
    server/budgets_test.cpp
    server/import_test.cpp
    server/editor_api_test.cpp
    server/postgres_test.cpp
    server/events_test.cpp
  )
  target_link_libraries(server_tests PRIVATE sodasumo_server_lib soda_warnings GTest::gtest_main)
  target_compile_definitions(server_tests PRIVATE
    SODA_PROJECT_MODELS="${CMAKE_SOURCE_DIR}/models"
    SODA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SODA_SERVER_BINARY="$<TARGET_FILE:sodasumo-server>"
    SODA_CLI_BINARY="$<TARGET_FILE:sodasumo>")
  add_dependencies(server_tests sodasumo-server sodasumo)
  # Each test file is a translation unit of its own (with the headers below
  # precompiled): test files keep their small helpers in anonymous
  # namespaces, and unity batches, which regroup whenever a file is added,
  # made same-named helpers of different files collide.
  set_target_properties(server_tests PROPERTIES UNITY_BUILD OFF)
  target_precompile_headers(server_tests PRIVATE
    <boost/asio.hpp> <boost/beast/core.hpp> <boost/beast/http.hpp> <boost/beast/websocket.hpp>
    <nlohmann/json.hpp> <gtest/gtest.h>)
  gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  # The same tests again on PostgreSQL (server_fixture.hpp, test_database);
  # each skips when no server is given (SODASUMO_TEST_POSTGRES).
  if(SODA_TEST_POSTGRES_PASS)
    gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "pg."
      PROPERTIES TIMEOUT 300 ENVIRONMENT SODASUMO_TEST_BACKEND=postgresql)
  endif()
endif()

# The long tests start first under ctest -j2 (test_costs.cmake); after the
# discovered tests' own include files, so the names exist when it runs.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/test_costs.cmake)
