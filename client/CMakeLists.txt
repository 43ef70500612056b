find_package(OpenSSL REQUIRED)
add_library(dynderiv_client case_tables.cc case_watch.cc completion_command.cc
  defaults_command.cc
  estimate_command.cc
  grid_command.cc grid_upload.cc identify_command.cc remote_commands.cc result_json.cc
  reporting_sink.cc run_command.cc server_connection.cc worker_command.cc)
target_link_libraries(dynderiv_client
  PUBLIC dynderiv_case_run dynderiv_solver dynderiv_proto_grpc gRPC::grpc++
         CLI11::CLI11
         nlohmann_json::nlohmann_json
  PRIVATE dynderiv_options OpenSSL::Crypto)

add_executable(dynderiv main.cc)
target_link_libraries(dynderiv PRIVATE dynderiv_client dynderiv_options)
target_compile_definitions(dynderiv PRIVATE DYNDERIV_VERSION="${PROJECT_VERSION}")
