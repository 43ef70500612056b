# The kill soak's CI version: 10 random SIGKILLs under load (the full
# study, 100 kills, is docs/soak.md's command).
add_test(NAME kill_soak_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_soak.py
          $<TARGET_FILE:dynderivd> ${CMAKE_CURRENT_BINARY_DIR}/scratch
          --kills 10)
set_tests_properties(kill_soak_test PROPERTIES LABELS soak TIMEOUT 600
  ENVIRONMENT "DYNDERIV_PYTHON_STUBS=${CMAKE_BINARY_DIR}/python")
