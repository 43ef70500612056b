# dynderiv_server: the daemon's store, queue, workers and gRPC service.
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
# Debian ships cpp-httplib compiled, with a pkg-config file (no CMake one).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# dynderiv_case_run: one stored case run and recorded, with no store and
# no service, for the daemon's worker threads and `dynderiv worker` alike.
add_library(dynderiv_case_run
  case_execution.cc
  case_id.cc
  derivative_proto.cc
  run_recorder.cc
  server_log.cc)
target_include_directories(dynderiv_case_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynderiv_case_run
  PUBLIC dynderiv_solver dynderiv_proto
  PRIVATE dynderiv_options)

add_library(dynderiv_server
  case_index.cc
  case_queue.cc
  cluster_job_store.cc
  case_outcome.cc
  case_scheduler.cc
  case_store.cc
  case_validation.cc
  command_runner.cc
  connection_pool.cc
  daemon.cc
  daemon_config.cc
  derivative_service.cc
  derivative_store.cc
  event_hub.cc
  grid_store.cc
  grid_upload.cc
  grpc_status.cc
  history_store.cc
  instance_lock.cc
  job_time_limit.cc
  prepared_cases.cc
  request_checks.cc
  schema.cc
  slurm_client.cc
  slurm_executor.cc
  spec_hash.cc
  store_record_sink.cc
  stored_history.cc
  sqlite_db.cc
  stream_reactors.cc
  token_auth.cc
  token_digest.cc
  validation_pool.cc
  web_api.cc
  web_report_server.cc
  worker_pool.cc
  worker_service.cc)
target_include_directories(dynderiv_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynderiv_server
  PUBLIC dynderiv_case_run dynderiv_solver dynderiv_proto_grpc gRPC::grpc++
         gRPC::grpc++_reflection SQLite::SQLite3 OpenSSL::Crypto
         PkgConfig::HTTPLIB
         nlohmann_json::nlohmann_json
  PRIVATE dynderiv_options)
target_compile_definitions(dynderiv_server PUBLIC
  DYNDERIV_VERSION="${PROJECT_VERSION}"
  DYNDERIV_WEB_ROOT="${PROJECT_SOURCE_DIR}/web-report"
  DYNDERIV_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/cases/reference")

add_executable(dynderivd main.cc)
target_link_libraries(dynderivd PRIVATE dynderiv_server CLI11::CLI11
  dynderiv_options)
