# The header-only helpers of base/ that hold logic of their own: the worker pool and
# parallel_for.
dvp_add_test(NAME dvp_base_tests
  SOURCES worker_pool_test.cpp
  LIBS dvp::base
  LABELS unit)
