# Fuzz targets (issue: soak and fuzz): each <name>.cc defines
# LLVMFuzzerTestOneInput over one parser of outside input and asserts an
# invariant of what it accepts (fuzz_check.h). With DYNDERIV_FUZZ (the
# `fuzz` preset: clang with -fsanitize=fuzzer,address,undefined) each is a
# libFuzzer binary; in every other build each links replay_main.cc, and
# ctest replays its corpus on every run: the seeds (the project's own files
# of that kind, named below, and those in tests/fuzz/corpus/<name>/) and
# every past finding (tests/fuzz/corpus/<name>/, named crash-* or
# regression-*). docs/fuzzing.md says how to run them.
# name:library:seed directories of the source tree (comma-separated)
set(DYNDERIV_FUZZ_TARGETS
  case_spec_fuzz:dynderiv_solver:cases,client/python/examples
  history_csv_fuzz:dynderiv_solver:cases/histories
  plot3d_fuzz:dynderiv_solver:
  daemon_config_fuzz:dynderiv_server:deploy
  web_query_fuzz:dynderiv_server:)
foreach(entry ${DYNDERIV_FUZZ_TARGETS})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 library)
  list(GET parts 2 seeds)
  set(seed_dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(seeds)
    string(REPLACE "," ";" seeds "${seeds}")
    foreach(dir ${seeds})
      list(APPEND seed_dirs ${PROJECT_SOURCE_DIR}/${dir})
    endforeach()
  endif()
  if(DYNDERIV_FUZZ)
    add_executable(${name} ${name}.cc)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${name}.cc replay_main.cc)
    add_test(NAME ${name}_replay COMMAND ${name} ${seed_dirs})
    set_tests_properties(${name}_replay PROPERTIES LABELS unit TIMEOUT 300)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${library} dynderiv_options)
endforeach()
