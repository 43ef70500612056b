add_executable(wind_axes_test wind_axes_test.cc)
target_link_libraries(wind_axes_test PRIVATE dynderiv_solver
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(wind_axes_test PROPERTIES LABELS integration)
