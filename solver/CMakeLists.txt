# The numerical core: no gRPC, no SQLite, never prints. One library per
# module, each linked only to the modules below it (DESIGN.md, "Each solver
# module is its own build target"); tests/solver/layering_test.py checks
# the include graph against the same order.
#
#   status, numerics                       the bottom
#   geometry  → numerics
#   grid      → geometry
#   flow      → grid
#   time, motion, loads → flow
#   ident     → numerics
#   theory    → geometry, ident
#   spec      → all of the above: defaults, validation, the resolved case
#   run       → spec: resolved case → simulation → observers → results
function(dynderiv_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(dynderiv_${name} ${M_SOURCES})
  target_include_directories(dynderiv_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(dynderiv_${name}
    PUBLIC ${M_DEPENDS} absl::status absl::statusor absl::strings
      absl::str_format Eigen3::Eigen
    PRIVATE dynderiv_options)
endfunction()

dynderiv_module(status
  SOURCES status/field_violation.cc
  DEPENDS dynderiv_proto absl::cord)
dynderiv_module(numerics
  SOURCES numerics/arc_length.cc numerics/cubic_spline.cc)
dynderiv_module(geometry
  SOURCES geometry/analytic_bodies.cc geometry/profile_body.cc
    geometry/fin_set.cc geometry/section_shape.cc geometry/segmented_body.cc
  DEPENDS dynderiv_numerics dynderiv_status)
dynderiv_module(grid
  SOURCES grid/block_metrics.cc grid/body_of_revolution_grid.cc
    grid/block_interface.cc grid/block_split.cc grid/wall_cut.cc grid/boundary_kind.cc grid/cgns_file.cc grid/elliptic_smoothing.cc grid/grid_quality.cc
    grid/normal_line_mesh.cc grid/outer_boundary.cc grid/output_file.cc
    grid/fin_on_wall_grid.cc grid/finned_body_grid.cc grid/flat_plate_grid.cc grid/plot3d.cc grid/wake_block.cc grid/section_grid.cc grid/structured_block.cc
    grid/vtk_writer.cc grid/wall_cell_height.cc grid/wall_clustering.cc
  DEPENDS dynderiv_geometry OpenMP::OpenMP_CXX)
target_include_directories(dynderiv_grid PRIVATE ${CGNS_INCLUDE_DIR})
target_link_libraries(dynderiv_grid PRIVATE ${CGNS_LIBRARY})
dynderiv_module(flow
  SOURCES flow/boundary_conditions.cc flow/flow_block.cc
    flow/flux_jacobian.cc flow/implicit_operator.cc flow/looping_flight.cc
    flow/residual.cc flow/shock_sensor.cc flow/viscous_flux.cc flow/face_centre_lines.cc
    flow/spalart_allmaras.cc flow/wall_distance.cc flow/interface_exchange.cc flow/multi_block_flow.cc
  DEPENDS dynderiv_grid OpenMP::OpenMP_CXX)
dynderiv_module(time
  SOURCES time/dual_time_stepper.cc time/fgmres.cc time/jacobian_perturbation.cc
    time/line_implicit_solver.cc
    time/newton_krylov_solver.cc time/segregated_turbulence.cc
    time/line_relaxation.cc time/lu_sgs.cc time/pseudo_time.cc time/solver_registry.cc
    time/time_terms.cc time/cauchy_test.cc time/multi_block_solver.cc
    time/time_spectral_operator.cc time/harmonic_balance_solver.cc
  DEPENDS dynderiv_flow)
dynderiv_module(motion
  SOURCES motion/free_coupling.cc motion/free_pitch_oscillator.cc
    motion/prescribed_motion.cc
  DEPENDS dynderiv_flow)
dynderiv_module(loads
  SOURCES loads/force_integrator.cc loads/wall_y_plus.cc
  DEPENDS dynderiv_flow)
dynderiv_module(ident
  SOURCES ident/chirp_z.cc ident/chirp_z_method.cc ident/derivative.cc
    ident/forced_identification.cc ident/forced_method_registry.cc
    ident/forced_problem.cc ident/fourier_method.cc ident/fourier_weights.cc
    ident/free_identification.cc ident/free_method_registry.cc
    ident/free_problem.cc ident/free_regression.cc
    ident/frequency_estimate.cc ident/harmonic_fit.cc ident/history_csv.cc
    ident/integral_method.cc ident/least_squares.cc
    ident/log_decrement_method.cc ident/modal_fit_method.cc
    ident/motion_projection.cc ident/phase_method.cc
    ident/regression_method.cc ident/time_history.cc
  DEPENDS dynderiv_numerics)
dynderiv_module(theory
  SOURCES theory/estimate.cc theory/newtonian_theory.cc
    theory/base_pressure.cc theory/finned_body_theory.cc theory/flat_plate_friction.cc theory/slender_body_theory.cc
    theory/thin_section_theory.cc
  DEPENDS dynderiv_geometry dynderiv_ident)
dynderiv_module(spec
  SOURCES spec/canonical_spec.cc spec/case_defaults.cc
    spec/case_estimates.cc spec/case_file.cc spec/field_checks.cc
    spec/flow_setup.cc spec/freestream.cc spec/geometry_from_spec.cc
    spec/grid_from_spec.cc spec/motion_from_spec.cc spec/resolved_case.cc
    spec/run_plan.cc
  DEPENDS dynderiv_proto dynderiv_status dynderiv_grid dynderiv_flow
    dynderiv_time dynderiv_motion dynderiv_loads dynderiv_ident
    dynderiv_theory)
dynderiv_module(run
  SOURCES run/case_run.cc run/checkpoint.cc run/checkpoint_plugin.cc
    run/cycle_convergence.cc run/flow_fields.cc run/flow_model.cc
    run/non_finite_load_guard.cc
    run/progress_printer.cc run/run_history.cc run/steady_run.cc
    run/thread_governor.cc run/base_part.cc run/unsteady_run.cc run/harmonic_balance_run.cc run/vtk_snapshot_writer.cc
  DEPENDS dynderiv_spec OpenMP::OpenMP_CXX)

# The whole core, for the server, the clients and the tests.
add_library(dynderiv_solver INTERFACE)
target_link_libraries(dynderiv_solver INTERFACE dynderiv_run)
