add_library(dynderiv_test_support ../support/cli_run.cc
  ../support/synthetic_history.cc)
target_link_libraries(dynderiv_test_support PUBLIC dynderiv_solver GTest::gtest
  PRIVATE dynderiv_options)

add_subdirectory(status)
add_subdirectory(numerics)
add_subdirectory(ident)
add_subdirectory(geometry)
add_subdirectory(grid)
add_subdirectory(flow)
add_subdirectory(time)
add_subdirectory(motion)
add_subdirectory(loads)
add_subdirectory(theory)
add_subdirectory(spec)
add_subdirectory(run)

add_executable(make_demo_histories ../support/make_demo_histories.cc)
target_link_libraries(make_demo_histories PRIVATE dynderiv_test_support
  dynderiv_options)
