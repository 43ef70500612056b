# Unit tests of the daemon's parts: the store, the queue, validation,
# configuration, authentication and the status mapping.
add_executable(server_unit_test case_store_test.cc case_queue_test.cc
  case_validation_test.cc daemon_config_test.cc grpc_status_test.cc
  admission_test.cc grid_store_test.cc instance_lock_test.cc
  slurm_client_test.cc
  slurm_executor_test.cc sqlite_db_test.cc)
target_link_libraries(server_unit_test PRIVATE dynderiv_server
  GTest::gmock_main dynderiv_options)
target_compile_definitions(server_unit_test PRIVATE
  DYNDERIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(server_unit_test PROPERTIES LABELS unit)
