# End-to-end tests of the `dynderiv` executable.
add_executable(identify_cli_test identify_cli_test.cc)
target_link_libraries(identify_cli_test PRIVATE dynderiv_test_support
  GTest::gmock_main nlohmann_json::nlohmann_json dynderiv_options)
target_compile_definitions(identify_cli_test PRIVATE
  DYNDERIV_CLI="$<TARGET_FILE:dynderiv>"
  DYNDERIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(identify_cli_test dynderiv)
gtest_discover_tests(identify_cli_test PROPERTIES LABELS e2e)
