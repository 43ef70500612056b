add_executable(run_unit_test checkpoint_test.cc cycle_convergence_test.cc
  run_history_test.cc thread_governor_test.cc unsteady_run_test.cc)
target_link_libraries(run_unit_test PRIVATE dynderiv_test_support
  GTest::gmock_main dynderiv_options)
target_compile_definitions(run_unit_test PRIVATE
  DYNDERIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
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

add_executable(harmonic_balance_test harmonic_balance_test.cc)
target_link_libraries(harmonic_balance_test PRIVATE dynderiv_test_support
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(harmonic_balance_test PROPERTIES LABELS verification
  TIMEOUT 1200 DISCOVERY_TIMEOUT 60)

add_executable(case_files_test case_files_test.cc)
target_link_libraries(case_files_test PRIVATE dynderiv_solver
  GTest::gtest_main dynderiv_options)
target_compile_definitions(case_files_test PRIVATE
  DYNDERIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(case_files_test PROPERTIES LABELS integration)

add_executable(free_run_test free_run_test.cc)
target_link_libraries(free_run_test PRIVATE dynderiv_solver
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(free_run_test PROPERTIES LABELS integration)

add_executable(cone_bracket_test cone_bracket_test.cc)
target_link_libraries(cone_bracket_test PRIVATE dynderiv_solver
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(cone_bracket_test PROPERTIES LABELS verification
  TIMEOUT 900)

add_executable(rotary_flap_test rotary_flap_test.cc)
target_link_libraries(rotary_flap_test PRIVATE dynderiv_solver
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(rotary_flap_test PROPERTIES LABELS verification
  TIMEOUT 900)

add_executable(loaded_grid_test loaded_grid_test.cc)
target_link_libraries(loaded_grid_test PRIVATE dynderiv_test_support
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(loaded_grid_test PROPERTIES LABELS integration)

# The coarse version of docs/ansr_rans_study.py: unsteady RANS against
# steady RANS on the same grid.
add_executable(rans_pitch_test rans_pitch_test.cc)
target_link_libraries(rans_pitch_test PRIVATE dynderiv_test_support
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(rans_pitch_test PROPERTIES LABELS verification
  TIMEOUT 900)

# The blunt cone's RANS steady start from the uniform flow.
add_executable(blunt_cone_rans_start_test blunt_cone_rans_start_test.cc)
target_link_libraries(blunt_cone_rans_start_test PRIVATE dynderiv_test_support
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(blunt_cone_rans_start_test PROPERTIES LABELS verification
  TIMEOUT 900)

# Roe's carbuncle at a blunt cone's bow shock, and its fix.
add_executable(bow_shock_symmetry_test bow_shock_symmetry_test.cc)
target_link_libraries(bow_shock_symmetry_test PRIVATE dynderiv_test_support
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(bow_shock_symmetry_test PROPERTIES LABELS verification)

# The coarse version of docs/basic_finner_study.py: the Basic Finner
# against the free-flight range on the study's coarsest grid.
add_executable(basic_finner_test basic_finner_test.cc)
target_link_libraries(basic_finner_test PRIVATE dynderiv_test_support
  GTest::gtest_main dynderiv_options)
target_compile_definitions(basic_finner_test PRIVATE
  DYNDERIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(basic_finner_test PROPERTIES LABELS verification
  TIMEOUT 900)

# The wake block in Euler flow against the forebody-only grid.
add_executable(wake_flow_test wake_flow_test.cc)
target_link_libraries(wake_flow_test PRIVATE dynderiv_test_support
  GTest::gtest_main dynderiv_options)
gtest_discover_tests(wake_flow_test PROPERTIES LABELS verification
  TIMEOUT 900)
