add_library(dynderiv_test_support ../support/synthetic_history.cc)
target_link_libraries(dynderiv_test_support PUBLIC dynderiv_solver
  PRIVATE dynderiv_options)

add_subdirectory(ident)
