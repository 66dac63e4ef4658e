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
)
target_link_libraries(soda_tests PRIVATE soda_common soda_warnings GTest::gtest_main)
target_compile_definitions(soda_tests PRIVATE
  SODA_SHARED_MODELS="${SODA_SHARED_MODELS}"
  SODA_SHARED_REFERENCE="${SODA_SHARED_REFERENCE}"
  SODA_PROJECT_MODELS="${CMAKE_SOURCE_DIR}/models")
gtest_discover_tests(soda_tests DISCOVERY_TIMEOUT 60)
