# Google Benchmark targets. CI builds them and smoke-runs each once (label
# bench); timings are read by people, never asserted. A benchmark that
# skips with an error (state.SkipWithError: the program still exits 0)
# fails its smoke test.
# run_bench's studies on the 172k-cell ANSR grid (grid:1) take minutes
# each: the smoke run takes their coarse twins (grid:0) only.
foreach(name ident_bench grid_bench flow_bench run_bench)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE dynderiv_test_support
    benchmark::benchmark dynderiv_options)
  set(filter .)
  if(name STREQUAL run_bench)
    set(filter -grid:1)
  endif()
  add_test(NAME ${name}_smoke
    COMMAND ${name} --benchmark_min_time=0.000001 --benchmark_filter=${filter})
  set_tests_properties(${name}_smoke PROPERTIES LABELS bench
    FAIL_REGULAR_EXPRESSION "ERROR OCCURRED"
    ENVIRONMENT DYNDERIV_BENCH_SMOKE=1)
endforeach()
# Minutes each on a loaded machine: started first (COST), not left for the
# end of a fresh clone's run.
set_tests_properties(run_bench_smoke flow_bench_smoke PROPERTIES COST 5000)
target_compile_definitions(run_bench PRIVATE
  DYNDERIV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The daemon: submit latency, sample inserts, database queries.
add_executable(service_bench service_bench.cc)
target_link_libraries(service_bench PRIVATE dynderiv_server
  benchmark::benchmark dynderiv_options)
add_test(NAME service_bench_smoke
  COMMAND service_bench --benchmark_min_time=0.000001 --benchmark_filter=.)
set_tests_properties(service_bench_smoke PROPERTIES LABELS bench TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# The Slurm executor: submission overhead and report ingest (issue 19).
add_executable(slurm_bench slurm_bench.cc)
target_link_libraries(slurm_bench PRIVATE dynderiv_server
  benchmark::benchmark dynderiv_options)
add_test(NAME slurm_bench_smoke
  COMMAND slurm_bench --benchmark_min_time=0.000001 --benchmark_filter=.)
set_tests_properties(slurm_bench_smoke PROPERTIES LABELS bench TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# The Python client's tables: a 10 000-row query into a DataFrame.
add_test(NAME python_client_bench_smoke
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_client_bench.py
          --rows 200 --samples 1000 --repeats 1)
set_tests_properties(python_client_bench_smoke PROPERTIES LABELS bench
  ENVIRONMENT "DYNDERIV_PYTHON_STUBS=${CMAKE_BINARY_DIR}/python")
