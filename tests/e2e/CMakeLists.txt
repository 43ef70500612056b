# End-to-end tests of a real dynderivd on loopback, driven by the Python
# script client (client/python) and the dynderiv CLI.
set(DYNDERIV_E2E_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)
foreach(name service_e2e_test bad_input_e2e_test grid_upload_e2e_test)
  add_test(NAME ${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py
            $<TARGET_FILE:dynderivd> $<TARGET_FILE:dynderiv>
            ${DYNDERIV_E2E_SCRATCH})
endforeach()
add_test(NAME durability_e2e_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/durability_e2e_test.py
          $<TARGET_FILE:dynderivd> ${DYNDERIV_E2E_SCRATCH})
add_test(NAME store_safety_e2e_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/store_safety_e2e_test.py
          $<TARGET_FILE:dynderivd> ${DYNDERIV_E2E_SCRATCH})
# Needs root: it mounts a small tmpfs to fill up and remount read-only
# (reported as skipped where it cannot).
add_test(NAME disk_full_e2e_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_e2e_test.py
          $<TARGET_FILE:dynderivd> ${DYNDERIV_E2E_SCRATCH})
set_tests_properties(disk_full_e2e_test PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME web_api_e2e_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/web_api_e2e_test.py
          $<TARGET_FILE:dynderivd> ${DYNDERIV_E2E_SCRATCH})
add_test(NAME concurrency_e2e_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/concurrency_e2e_test.py
          $<TARGET_FILE:dynderivd> ${DYNDERIV_E2E_SCRATCH} 20)
# A real one-node Slurm cluster on loopback (deploy/slurm/cluster.sh);
# skipped where Slurm is not installed, unless DYNDERIV_REQUIRE_SLURM=1.
add_test(NAME slurm_e2e_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_e2e_test.py
          $<TARGET_FILE:dynderivd> $<TARGET_FILE:dynderiv>
          ${PROJECT_SOURCE_DIR}/deploy/slurm/cluster.sh ${DYNDERIV_E2E_SCRATCH})
# The suite's longest test (about 3 minutes, mostly one case waiting out
# Slurm's one-minute time limit): a high COST makes ctest start it first,
# beside the others, even on a fresh clone with no timings recorded.
set_tests_properties(slurm_e2e_test PROPERTIES SKIP_RETURN_CODE 77
  COST 10000)
set_tests_properties(service_e2e_test bad_input_e2e_test durability_e2e_test
  grid_upload_e2e_test slurm_e2e_test
  store_safety_e2e_test disk_full_e2e_test
  web_api_e2e_test concurrency_e2e_test PROPERTIES LABELS e2e TIMEOUT 600
  ENVIRONMENT "DYNDERIV_PYTHON_STUBS=${CMAKE_BINARY_DIR}/python")
