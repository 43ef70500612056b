# Unit tests of the shared numerical building blocks.
add_executable(numerics_unit_test cubic_spline_test.cc)
target_link_libraries(numerics_unit_test PRIVATE dynderiv_solver
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(numerics_unit_test PROPERTIES LABELS unit)
