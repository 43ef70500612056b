add_executable(grid_unit_test block_interface_test.cc block_metrics_test.cc cgns_file_test.cc plot3d_test.cc
  wall_clustering_test.cc wall_cut_test.cc)
target_link_libraries(grid_unit_test PRIVATE dynderiv_solver flow_test_grids GTest::gmock_main
  dynderiv_options)
target_include_directories(grid_unit_test PRIVATE ${CGNS_INCLUDE_DIR})
target_link_libraries(grid_unit_test PRIVATE ${CGNS_LIBRARY})
gtest_discover_tests(grid_unit_test PROPERTIES LABELS unit)

# Generators and file formats, verified against exact geometry.
add_executable(grid_verification_test body_of_revolution_grid_test.cc
  finned_body_grid_test.cc flat_plate_grid_test.cc section_grid_test.cc
  wake_block_test.cc)
target_link_libraries(grid_verification_test PRIVATE dynderiv_solver
  GTest::gmock_main dynderiv_options)
gtest_discover_tests(grid_verification_test PROPERTIES LABELS verification)
