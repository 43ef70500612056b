add_executable(run_unit_test run_plan_test.cc checkpoint_test.cc)
target_link_libraries(run_unit_test PRIVATE dynderiv_test_support
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(run_unit_test PROPERTIES LABELS unit)

add_executable(run_restart_test restart_test.cc)
target_link_libraries(run_restart_test PRIVATE dynderiv_test_support
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(run_restart_test PROPERTIES LABELS integration)

add_executable(thin_section_theory_test thin_section_theory_test.cc)
target_link_libraries(thin_section_theory_test PRIVATE dynderiv_test_support
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(thin_section_theory_test PROPERTIES LABELS verification
  TIMEOUT 1200 DISCOVERY_TIMEOUT 60)
