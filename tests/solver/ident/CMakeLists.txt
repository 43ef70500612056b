# Unit tests of the numerical building blocks.
add_executable(ident_unit_test
  chirp_z_test.cc
  fourier_weights_test.cc
  history_csv_test.cc
  least_squares_test.cc)
target_link_libraries(ident_unit_test PRIVATE dynderiv_solver GTest::gmock_main
  dynderiv_options)
gtest_discover_tests(ident_unit_test PROPERTIES LABELS unit)

# Verification rung 1: identification on synthetic signals with known
# derivatives.
add_executable(ident_verification_test
  forced_identification_test.cc
  free_identification_test.cc
  bad_input_test.cc)
target_link_libraries(ident_verification_test PRIVATE dynderiv_test_support
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(ident_verification_test PROPERTIES LABELS verification)
