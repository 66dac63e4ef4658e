include(GoogleTest)

add_executable(soda_tests
  test_support.cpp
  classic_reference_test.cpp
  league_test.cpp
  model_xml_test.cpp
  model_hash_test.cpp
  classic_rules_test.cpp
  broad_phase_test.cpp
  bout_test.cpp
  arena_test.cpp
  replay_test.cpp
  project_models_test.cpp
  cli_test.cpp
)
target_link_libraries(soda_tests PRIVATE sodasumo_cli_lib soda_common soda_warnings GTest::gtest_main
  pugixml::static ${XXHASH_STATIC} nlohmann_json::nlohmann_json)
target_compile_definitions(soda_tests PRIVATE
  SODA_SHARED_MODELS="${SODA_SHARED_MODELS}"
  SODA_SHARED_REFERENCE="${SODA_SHARED_REFERENCE}"
  SODA_PROJECT_MODELS="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(soda_tests DISCOVERY_TIMEOUT 60)

# The real binary, as a user runs it: exit codes and one-line errors.
add_test(NAME cli.version COMMAND sodasumo --version)
add_test(NAME cli.validate_project_models COMMAND sh -c "$<TARGET_FILE:sodasumo> validate ${CMAKE_SOURCE_DIR}/models/*.xml")
add_test(NAME cli.unknown_command COMMAND sodasumo wrestle)
set_tests_properties(cli.unknown_command PROPERTIES WILL_FAIL TRUE)
