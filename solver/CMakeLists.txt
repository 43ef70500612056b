# dynderiv_solver: the numerical core. No gRPC, no SQLite, never prints.
add_library(dynderiv_solver
  ident/chirp_z.cc
  ident/chirp_z_method.cc
  ident/cubic_spline.cc
  ident/derivative.cc
  ident/forced_identification.cc
  ident/forced_method_registry.cc
  ident/forced_problem.cc
  ident/fourier_method.cc
  ident/fourier_weights.cc
  ident/free_identification.cc
  ident/free_method_registry.cc
  ident/free_problem.cc
  ident/free_regression.cc
  ident/frequency_estimate.cc
  ident/harmonic_fit.cc
  ident/history_csv.cc
  ident/integral_method.cc
  ident/least_squares.cc
  ident/log_decrement_method.cc
  ident/modal_fit_method.cc
  ident/motion_projection.cc
  ident/phase_method.cc
  ident/regression_method.cc
  ident/time_history.cc)
target_include_directories(dynderiv_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynderiv_solver
  PUBLIC absl::status absl::statusor absl::strings absl::str_format Eigen3::Eigen
  PRIVATE dynderiv_options)
