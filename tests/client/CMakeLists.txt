# End-to-end tests of the `dynderiv` executable.
foreach(name identify_cli_test grid_cli_test run_cli_test)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE dynderiv_test_support
    GTest::gmock_main nlohmann_json::nlohmann_json dynderiv_options)
  target_compile_definitions(${name} PRIVATE
    DYNDERIV_CLI="$<TARGET_FILE:dynderiv>"
    DYNDERIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} dynderiv)
  gtest_discover_tests(${name} PROPERTIES LABELS e2e)
endforeach()

# The VTK output parsed by an independent XML parser (Python's ElementTree)
# and compared point by point with the ASCII Plot3D output.
add_test(NAME vtk_output_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_output_test.py
          $<TARGET_FILE:dynderiv> ${PROJECT_SOURCE_DIR}/cases)
set_tests_properties(vtk_output_test PROPERTIES LABELS e2e)

# kill -9 mid-run, --resume, and the result equals an uninterrupted run's.
add_test(NAME restart_cli_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_cli_test.py
          $<TARGET_FILE:dynderiv> ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(restart_cli_test PROPERTIES LABELS e2e TIMEOUT 600)

# The Python package (client/python): pip install into fresh virtual
# environments with no package index, the README's quick start against a
# daemon, typed errors, the sdist and an editable install; and the example
# notebook executed headless. Debian's python3, which sees python3-grpcio.
add_test(NAME python_package_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/package_test.py
          $<TARGET_FILE:dynderivd> ${PROJECT_VERSION}
          ${CMAKE_CURRENT_BINARY_DIR}/scratch)
add_test(NAME python_notebook_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/notebook_test.py
          $<TARGET_FILE:dynderivd> ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(python_package_test python_notebook_test PROPERTIES
  LABELS e2e TIMEOUT 900)

# Shell completion (bash, zsh) driven in the real shells, and the examples
# in every subcommand's --help.
add_test(NAME completion_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.py
          $<TARGET_FILE:dynderiv> ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(completion_test PROPERTIES LABELS e2e TIMEOUT 120)
