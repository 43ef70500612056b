add_library(dynderiv_client estimate_command.cc grid_command.cc
  identify_command.cc result_json.cc run_command.cc)
target_link_libraries(dynderiv_client
  PUBLIC dynderiv_solver CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE dynderiv_options)

add_executable(dynderiv main.cc)
target_link_libraries(dynderiv PRIVATE dynderiv_client dynderiv_options)
