add_library(flow_test_grids flow_test_grids.cc)
target_link_libraries(flow_test_grids PUBLIC dynderiv_solver
  PRIVATE dynderiv_options)

# Verification rungs 2-4 and the steady-convergence requirement.
add_executable(flow_verification_test couette_flow_test.cc
  freestream_preservation_test.cc
  isentropic_vortex_test.cc loads_and_robustness_test.cc
  laminar_flat_plate_test.cc laminar_section_test.cc navier_stokes_mms_test.cc
  spalart_allmaras_test.cc
  turbulent_flat_plate_test.cc
  fin_on_wall_test.cc oblique_shock_test.cc stokes_second_problem_test.cc taylor_maccoll_test.cc)
target_link_libraries(flow_verification_test PRIVATE flow_test_grids
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(flow_verification_test PROPERTIES LABELS verification)

add_executable(flow_unit_test euler_flux_test.cc flux_jacobian_test.cc implicit_operator_test.cc
  multi_block_residual_test.cc
  rigid_pose_test.cc shock_sensor_test.cc
  wall_boundary_test.cc)
target_link_libraries(flow_unit_test PRIVATE flow_test_grids GTest::gmock_main
  dynderiv_options)
gtest_discover_tests(flow_unit_test PROPERTIES LABELS unit)
