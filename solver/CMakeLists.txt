# dynderiv_solver: the numerical core. No gRPC, no SQLite, never prints.
add_library(dynderiv_solver
  flow/boundary_conditions.cc
  flow/flow_block.cc
  flow/flux_scheme.cc
  flow/residual.cc
  geometry/analytic_bodies.cc
  geometry/geometry_from_spec.cc
  geometry/profile_body.cc
  geometry/section_shape.cc
  geometry/segmented_body.cc
  grid/block_metrics.cc
  grid/body_of_revolution_grid.cc
  grid/elliptic_smoothing.cc
  grid/grid_from_spec.cc
  grid/grid_quality.cc
  grid/normal_line_mesh.cc
  grid/outer_boundary.cc
  grid/output_file.cc
  grid/plot3d.cc
  grid/section_grid.cc
  grid/structured_block.cc
  grid/vtk_writer.cc
  grid/wall_clustering.cc
  ident/chirp_z.cc
  ident/chirp_z_method.cc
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
  ident/time_history.cc
  loads/force_integrator.cc
  numerics/arc_length.cc
  run/case_file.cc
  time/lu_sgs.cc
  time/pseudo_time.cc
  numerics/cubic_spline.cc)
target_include_directories(dynderiv_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynderiv_solver
  PUBLIC dynderiv_proto absl::status absl::statusor absl::strings
    absl::str_format Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE dynderiv_options)
