# Unit tests of the field-violation payload every edge reads.
add_executable(status_unit_test field_violation_test.cc)
target_link_libraries(status_unit_test PRIVATE dynderiv_solver
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(status_unit_test PROPERTIES LABELS unit)
