# bench/: the helpers of the benchmarks that need checking of their own (the optimality-gap
# benchmark's reference search).
dvp_add_test(NAME dvp_bench_tests
  SOURCES optimality_search_test.cpp ${PROJECT_SOURCE_DIR}/bench/optimality_search.cpp
  LIBS dvp::sim
  LABELS unit)
target_include_directories(dvp_bench_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench ${PROJECT_SOURCE_DIR}/sim/src
                           ${PROJECT_SOURCE_DIR}/sim/src/cost)
