add_executable(spec_unit_test resolved_case_test.cc case_defaults_test.cc
  motion_from_spec_test.cc run_plan_test.cc)
target_link_libraries(spec_unit_test PRIVATE dynderiv_spec
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(spec_unit_test PROPERTIES LABELS unit)

# No solver module includes a header of a module above it (DESIGN.md's
# order, the same the CMake targets link in solver/CMakeLists.txt).
add_test(NAME solver_layering_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py
    ${PROJECT_SOURCE_DIR}/solver)
set_tests_properties(solver_layering_test PROPERTIES LABELS unit)
