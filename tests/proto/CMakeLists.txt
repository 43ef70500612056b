add_executable(case_proto_test case_proto_test.cc)
target_link_libraries(case_proto_test PRIVATE dynderiv_proto GTest::gmock_main
  dynderiv_options)
target_compile_definitions(case_proto_test PRIVATE
  DYNDERIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(case_proto_test PROPERTIES LABELS unit)

# Debian's interpreter, which sees python3-protobuf and python3-grpcio
# (a python3 earlier on PATH, e.g. pyenv's, may not).
find_program(DYNDERIV_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DYNDERIV_PYTHON3)
  find_program(DYNDERIV_PYTHON3 python3 REQUIRED)
endif()

# The Python stubs import and read a case file through protobuf's JSON mapping.
add_test(NAME python_stubs_read_case_files
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
          ${DYNDERIV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python_stubs_test.py
          ${PROJECT_SOURCE_DIR}/cases)
set_tests_properties(python_stubs_read_case_files PROPERTIES LABELS unit)
