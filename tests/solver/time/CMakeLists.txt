add_executable(time_unit_test line_implicit_solver_test.cc fgmres_test.cc
  jacobian_perturbation_test.cc
  newton_krylov_solver_test.cc
  dual_time_stepper_test.cc cauchy_test_test.cc time_terms_test.cc
  pseudo_time_test.cc multi_block_solver_test.cc
  time_spectral_operator_test.cc cfl_penalty_test.cc)
target_link_libraries(time_unit_test PRIVATE flow_test_grids
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(time_unit_test PROPERTIES LABELS unit)
