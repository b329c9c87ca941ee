# tune/: each optimiser on functions with a known minimum, its determinism, its budget.
dvp_add_test(NAME dvp_tune_tests
  SOURCES random_test.cpp twiddle_test.cpp genetic_test.cpp cmaes_test.cpp random_search_test.cpp
  LIBS dvp::tune
  LABELS unit)
