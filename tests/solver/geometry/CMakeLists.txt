add_executable(geometry_test bodies_test.cc section_shape_test.cc)
target_link_libraries(geometry_test PRIVATE dynderiv_solver GTest::gmock_main
  dynderiv_options)
gtest_discover_tests(geometry_test PROPERTIES LABELS unit)
