# Google Benchmark targets. CI builds them and smoke-runs each once (label
# bench); timings are read by people, never asserted.
add_executable(ident_bench ident_bench.cc)
target_link_libraries(ident_bench PRIVATE dynderiv_test_support
  benchmark::benchmark dynderiv_options)
add_test(NAME ident_bench_smoke
  COMMAND ident_bench --benchmark_min_time=0.000001
          --benchmark_filter=.)
set_tests_properties(ident_bench_smoke PROPERTIES LABELS bench)
